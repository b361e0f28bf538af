# The fresh-machine promise: every Python module the project imports is installed by
# scripts/install-deps.sh (scripts/python-modules.txt). Debian's interpreter, as the tests use.
add_test(NAME deps.python_imports
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_imports_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(deps.python_imports PROPERTIES LABELS unit)
