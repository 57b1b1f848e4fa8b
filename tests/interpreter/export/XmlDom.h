// SPDX-License-Identifier: GPL-3.0-or-later
// A small element tree read with expat, so the export tests check the XML a
// real parser sees rather than the text btsynth meant to write.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace btsynth::test {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  // in document order
  std::vector<XmlElement> children;
  std::string text;  // character data directly inside, concatenated

  // The value of attribute `key`, or nullopt.
  std::optional<std::string> attribute(const std::string& key) const;
  // The children named `childName`, in order.
  std::vector<const XmlElement*> childrenNamed(const std::string& childName) const;
};

struct XmlParseResult {
  std::optional<XmlElement> root;
  std::string error;  // "line 3: mismatched tag" when root is empty
};

XmlParseResult parseXml(const std::string& text);

}  // namespace btsynth::test
