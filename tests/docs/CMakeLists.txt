# The README and the manual (docs/) against the repository: every relative link, heading anchor, source
# path and `make` target they name exists (check_docs.py); no tracked file names a path outside the
# repository (check_docs.py --self-contained); and the checker itself on made-up pages.
add_test(NAME docs.references COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.self_contained COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py --self-contained ${PROJECT_SOURCE_DIR})
add_test(NAME docs.checker COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_test.py)
set_tests_properties(docs.references docs.self_contained docs.checker PROPERTIES LABELS docs)
