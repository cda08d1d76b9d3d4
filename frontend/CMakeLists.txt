ltlc_add_library(frontend
  SOURCES
    diagnostic.cpp
    formula.cpp
    formula_parse.cpp
    formula_print.cpp
    lasso.cpp
    word.cpp
  DEPS
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
