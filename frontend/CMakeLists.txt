ltlc_add_library(frontend
  SOURCES
    diagnostic.cpp
    formula.cpp
    formula_parse.cpp
    formula_print.cpp
    formula_rewrite.cpp
    spec.cpp
    spec_check.cpp
    spec_json.cpp
    spec_lexer.cpp
    spec_params.cpp
    spec_parse.cpp
    spec_suggest.cpp
    lasso.cpp
    word.cpp
  DEPS
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
