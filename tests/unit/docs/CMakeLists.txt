# The Markdown's relative links, and the repository paths the READMEs name, all exist
# (check_links.sh says which file and line when one does not).
kestrel_script_test(NAME docs_links LABELS unit TIMEOUT 60
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_links.sh ${CMAKE_SOURCE_DIR})
