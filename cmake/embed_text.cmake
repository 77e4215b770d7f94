# Compiles a text catalogue (docs/architecture.md, "Languages") into the binary: writes a C++ file that
# registers the TOML text under its folder's name. cmake -DIN=text.toml -DOUT=file.cpp -DNAME=folder -P this
file(READ "${IN}" text)
if(text MATCHES "\\)cglab_text\"")
  message(FATAL_ERROR "${IN} contains the raw-string terminator )cglab_text\"")
endif()
file(WRITE "${OUT}.tmp" "// Generated from ${NAME}/text.toml by cmake/embed_text.cmake: do not edit.\n"
     "#include \"common/i18n/text.h\"\n"
     "static const cglab::TextCatalogue kCatalogue(\"${NAME}\", R\"cglab_text(${text})cglab_text\");\n")
file(RENAME "${OUT}.tmp" "${OUT}")
