// SPDX-License-Identifier: GPL-3.0-or-later
#include "tests/interpreter/export/XmlDom.h"

#include <expat.h>

namespace btsynth::test {

std::optional<std::string> XmlElement::attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return v;
  return std::nullopt;
}

std::vector<const XmlElement*> XmlElement::childrenNamed(const std::string& childName) const {
  std::vector<const XmlElement*> out;
  for (const XmlElement& c : children)
    if (c.name == childName) out.push_back(&c);
  return out;
}

namespace {

// The open elements, innermost last; the document root stays at the bottom.
struct Builder {
  std::vector<XmlElement> open;
  std::optional<XmlElement> done;
};

void onStart(void* data, const XML_Char* name, const XML_Char** attrs) {
  auto* b = static_cast<Builder*>(data);
  XmlElement e;
  e.name = name;
  for (size_t i = 0; attrs[i] != nullptr; i += 2) e.attributes.emplace_back(attrs[i], attrs[i + 1]);
  b->open.push_back(std::move(e));
}

void onEnd(void* data, const XML_Char*) {
  auto* b = static_cast<Builder*>(data);
  XmlElement e = std::move(b->open.back());
  b->open.pop_back();
  if (b->open.empty()) b->done = std::move(e);
  else b->open.back().children.push_back(std::move(e));
}

void onText(void* data, const XML_Char* s, int len) {
  auto* b = static_cast<Builder*>(data);
  if (!b->open.empty()) b->open.back().text.append(s, size_t(len));
}

}  // namespace

XmlParseResult parseXml(const std::string& text) {
  XmlParseResult r;
  Builder b;
  XML_Parser p = XML_ParserCreate("UTF-8");
  XML_SetUserData(p, &b);
  XML_SetElementHandler(p, onStart, onEnd);
  XML_SetCharacterDataHandler(p, onText);
  if (XML_Parse(p, text.data(), int(text.size()), XML_TRUE) == XML_STATUS_ERROR) {
    r.error = "line " + std::to_string(XML_GetCurrentLineNumber(p)) + ": " +
              XML_ErrorString(XML_GetErrorCode(p));
  } else {
    r.root = std::move(b.done);
  }
  XML_ParserFree(p);
  return r;
}

}  // namespace btsynth::test
