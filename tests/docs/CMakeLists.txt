# The README and the manual (docs/) against the repository: every relative link, heading anchor, source
# path and `make` target they name exists (check_docs.py); and the checker itself on made-up pages.
add_test(NAME docs.references COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.checker COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_test.py)
set_tests_properties(docs.references docs.checker PROPERTIES LABELS docs)
