# Every citation of a project document (a *.md path, with its #section anchor) resolves to a file and heading
# of the tree (check_citations.sh; docs/development.md#comments-and-citations).
add_test(NAME docs_citations COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_citations PROPERTIES TIMEOUT 60 LABELS docs)
