# cmake -DIN=FILE -DOUT=FILE.inc -P embed_text.cmake: FILE's text as a C++ raw string literal
# (R"PY(...)PY"), for an #include in an initializer. OUT is rewritten only when it changes.
file(READ "${IN}" text)
string(FIND "${text}" ")PY\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN}: contains )PY\" and cannot be embedded as R\"PY(...)PY\"")
endif()
file(WRITE "${OUT}.tmp" "R\"PY(${text})PY\"\n")
configure_file("${OUT}.tmp" "${OUT}" COPYONLY)
file(REMOVE "${OUT}.tmp")
