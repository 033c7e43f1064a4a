# The README and the manual (docs/) against the repository: every relative link, heading anchor, source
# path and `make` target they name exists (check_docs.py); no tracked file names a path outside the
# repository (check_docs.py --self-contained); the layers' includes follow docs/layout.md's table
# (check_layers.py); and the checkers themselves on made-up pages and trees.
add_test(NAME docs.references COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.self_contained COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py --self-contained ${PROJECT_SOURCE_DIR})
add_test(NAME docs.layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.layers_checker COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py)
add_test(NAME docs.checker COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_test.py)
set_tests_properties(docs.references docs.self_contained docs.layers docs.layers_checker docs.checker
                     PROPERTIES LABELS docs)
