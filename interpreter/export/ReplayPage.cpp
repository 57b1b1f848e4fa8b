// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/export/ReplayPage.h"

#include <string_view>

#include <nlohmann/json.hpp>

namespace btsynth::interp {

extern const char kReplayPageTemplate[];   // ReplayPageText.cpp, generated from ReplayPage.html

namespace {

constexpr std::string_view kSlot = "/*BTSYNTH_DATA*/";

// value, count, value, count, ... over the cells in order.
template <class T>
nlohmann::json runLengths(const std::vector<T>& cells) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < cells.size();) {
    size_t j = i;
    while (j < cells.size() && cells[j] == cells[i]) ++j;
    out.push_back(int64_t(cells[i]));
    out.push_back(int64_t(j - i));
    i = j;
  }
  return out;
}

}  // namespace

ReplayPageResult replayPage(const ReplayInput& in) {
  ReplayPageResult r;
  nlohmann::json data = {{"format", "btsynth-replay"}, {"version", 1}, {"title", in.title}};
  nlohmann::json trace = nlohmann::json::array();
  if (in.trace) {
    size_t line = 0;
    for (const std::string& text : *in.trace) {
      ++line;
      nlohmann::json v = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
      if (!v.is_object()) {
        r.error = "trace line " + std::to_string(line) + " is not a JSON object";
        return r;
      }
      trace.push_back(std::move(v));
    }
  }
  data["trace"] = std::move(trace);
  if (const ReplayWinning* w = in.winning) {
    nlohmann::json legs = nlohmann::json::array();
    for (const auto& leg : w->legs) legs.push_back({{"action", leg.action}, {"layers", runLengths(leg.layer)}});
    data["winning"] = {{"mission", w->mission},
                       {"rows", w->rows},
                       {"cols", w->cols},
                       {"start", w->start ? nlohmann::json::array({w->start->first, w->start->second}) : nlohmann::json()},
                       {"realizable", w->realizable},
                       {"safe", runLengths(w->safe)},
                       {"legs", std::move(legs)}};
  } else {
    data["winning"] = nullptr;
  }
  // Inside <script>, "</script" or "<!--" would end or confuse the data:
  // every '<' is written as \u003c (it appears only inside JSON strings).
  const std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(json.size() + json.size() / 64);
  for (char c : json) {
    if (c == '<') escaped += "\\u003c";
    else escaped += c;
  }
  const std::string_view page(kReplayPageTemplate);
  const size_t slot = page.find(kSlot);
  if (slot == std::string_view::npos) {
    r.error = "the replay page's template has no data slot (a bug)";
    return r;
  }
  r.html.reserve(page.size() + escaped.size());
  r.html.append(page.substr(0, slot)).append(escaped).append(page.substr(slot + kSlot.size()));
  return r;
}

}  // namespace btsynth::interp
