# SPDX-License-Identifier: GPL-3.0-or-later
# The language front end: lexer, parser, formulas, classifier, diagnostics.
add_library(btsynth_lang STATIC
  Classifier.cpp
  Diagnostic.cpp
  Formula.cpp
  FormulaParser.cpp
  HelpText.cpp
  Keywords.cpp
  Lexer.cpp
  ParseContext.cpp
  Parser.cpp
  Source.cpp
  Terms.cpp
  Utf8.cpp
)
target_include_directories(btsynth_lang PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(btsynth_lang PUBLIC cxx_std_20)
