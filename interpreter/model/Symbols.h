// SPDX-License-Identifier: GPL-3.0-or-later
// Interned names: facts, events and inputs are strings to the user and small
// integers to the engine, so that a condition tick is an array lookup.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace btsynth::interp {

class Interner {
 public:
  uint32_t intern(const std::string& s) {
    auto [it, added] = ids_.try_emplace(s, static_cast<uint32_t>(names_.size()));
    if (added) names_.push_back(s);
    return it->second;
  }
  // UINT32_MAX when `s` was never interned.
  uint32_t find(const std::string& s) const {
    auto it = ids_.find(s);
    return it == ids_.end() ? UINT32_MAX : it->second;
  }
  const std::string& name(uint32_t id) const { return names_[id]; }
  size_t size() const { return names_.size(); }

 private:
  std::map<std::string, uint32_t> ids_;
  std::vector<std::string> names_;
};

// The symbol tables of one session.
struct Symbols {
  Interner facts;     // persistent ground atoms, e.g. "holding(R, O)"
  Interner events;    // instantaneous ground atoms, e.g. "image(p1)"
  Interner inputs;    // environment-controlled propositions
  Interner objects;   // object names, in declaration order
};

}  // namespace btsynth::interp
