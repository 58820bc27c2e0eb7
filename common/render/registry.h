// SPDX-License-Identifier: Apache-2.0
#pragma once
// Renderers by name ("raycast:embree", "raster:tiled", ...). Each renderer library adds its
// own with a register_renderers(RendererRegistry&) function; app/ assembles the full set.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/render/renderer.h"

namespace rvr {

class RendererRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Renderer>()>;

  void add(std::string name, std::string description, Factory factory);
  // Throws InputError listing the known names when `name` is unknown.
  std::unique_ptr<Renderer> create(std::string_view name) const;
  bool contains(std::string_view name) const;
  std::vector<std::string> names() const;  // in registration order
  std::string description(std::string_view name) const;

 private:
  struct Entry {
    std::string name, description;
    Factory factory;
  };
  std::vector<Entry> entries_;
};

}  // namespace rvr
