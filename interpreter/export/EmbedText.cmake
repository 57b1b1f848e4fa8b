# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DINPUT=FILE -DOUTPUT=FILE.cpp -DSYMBOL=NAME -P EmbedText.cmake
# Writes a C++ file defining `extern const char NAME[]` as the text of INPUT
# (a raw string; INPUT must not contain the delimiter `)btsynth_page"`).
file(READ "${INPUT}" text)
string(FIND "${text}" ")btsynth_page\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )btsynth_page\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by interpreter/export/EmbedText.cmake: do not edit.\n"
  "namespace btsynth::interp {\nextern const char ${SYMBOL}[];\n"
  "const char ${SYMBOL}[] = R\"btsynth_page(${text})btsynth_page\";\n}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
