# The Debian package in a clean bookworm root (issue 19): runs only where mmdebstrap is installed, else skips.
add_test(NAME package_install_clean_root
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_in_clean_root.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/clean_root ${PROJECT_VERSION})
# COST: started first, beside the rest (it waits on downloads and dpkg much of its 2-3 minutes), not alone at the end.
set_tests_properties(package_install_clean_root PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 1000)
