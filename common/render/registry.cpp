// SPDX-License-Identifier: Apache-2.0
#include "common/render/registry.h"

#include "common/util/error.h"

namespace rvr {

void RendererRegistry::add(std::string name, std::string description, Factory factory) {
  entries_.push_back({std::move(name), std::move(description), std::move(factory)});
}

bool RendererRegistry::contains(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return true;
  return false;
}

std::vector<std::string> RendererRegistry::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.name);
  return out;
}

std::string RendererRegistry::description(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return e.description;
  return {};
}

std::unique_ptr<Renderer> RendererRegistry::create(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return e.factory();
  std::string known;
  for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  throw_input_error("unknown renderer '" + std::string(name) +
                    "'; known renderers: " + (known.empty() ? "none" : known));
}

}  // namespace rvr
