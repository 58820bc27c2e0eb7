// SPDX-License-Identifier: Apache-2.0
#include "common/render/tiles.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

#include "common/render/render_progress.h"
#include "common/util/parallel.h"
#include "common/util/streaming_copy.h"
#include "common/util/tsan_handoff.h"

namespace rvr {

void for_each_tile(int width, int height, int threads,
                   const std::function<void(const Tile&, int worker)>& tile_fn, int tile_size,
                   RenderProgress* progress) {
  const int tiles_x = (width + tile_size - 1) / tile_size;
  const int tiles_y = (height + tile_size - 1) / tile_size;
  const int tile_count = tiles_x * tiles_y;
  auto make_tile = [&](int i) {
    const int tx = i % tiles_x, ty = i / tiles_x;
    return Tile{tx * tile_size, ty * tile_size, std::min(width, (tx + 1) * tile_size),
                std::min(height, (ty + 1) * tile_size), i};
  };
  begin_progress(progress, ProgressUnit::Tiles, uint64_t(tile_count));
  threads = resolve_thread_count(threads);
  if (threads == 1) {
    for (int i = 0; i < tile_count; ++i) {
      tile_fn(make_tile(i), 0);
      count_progress(progress, 0, 1);
    }
    streaming_copy_fence();
    return;
  }
  tbb::task_arena arena(threads);
  tsan_fork();
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, tile_count), tsan_task([&](const tbb::blocked_range<int>& r) {
          const int worker = tbb::this_task_arena::current_thread_index();
          for (int i = r.begin(); i < r.end(); ++i) {
            tile_fn(make_tile(i), worker);
            count_progress(progress, worker, 1);
          }
          streaming_copy_fence();  // once per range: a fence waits for every store in flight
        }));
  });
  tsan_join();
}

}  // namespace rvr
