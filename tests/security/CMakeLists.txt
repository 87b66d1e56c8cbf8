find_package(nlohmann_json REQUIRED)

# DDS Security: a naoxcs-server secured with a keystore scripts/make-keystore.sh makes for the test,
# and participants with and without credentials against it.
naoxcs_add_test(NAME secure_dds_test
  SOURCES secure_dds_test.cpp security_config_test.cpp test_keystore.cpp forked_participant.cpp
  LIBS naoxcs::client_link naoxcs_dds_test_support nlohmann_json::nlohmann_json)
add_dependencies(secure_dds_test naoxcs-server naoxcs-client)
