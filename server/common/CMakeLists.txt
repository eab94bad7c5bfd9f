add_library(armd_common INTERFACE)
target_include_directories(armd_common INTERFACE ${PROJECT_SOURCE_DIR}/server)
target_compile_features(armd_common INTERFACE cxx_std_20)

# Structured key=value logging shared by every component (see log.hpp).
add_library(armd_log STATIC log.cpp)
target_link_libraries(armd_log PUBLIC armd_common)
armd_warnings(armd_log)

# Finds shipped files (config, scenarios, page) beside an installed program or in the checkout.
add_library(armd_resource_path STATIC resource_path.cpp)
target_link_libraries(armd_resource_path PUBLIC armd_common)
armd_warnings(armd_resource_path)

# The config file as text: read, one section replaced, written back atomically.
find_package(nlohmann_json 3 REQUIRED)
add_library(armd_config_file STATIC config_file.cpp)
target_link_libraries(armd_config_file PUBLIC armd_common nlohmann_json::nlohmann_json)
armd_warnings(armd_config_file)

# Timestamps as ISO 8601 UTC text, the form the API and the config files use.
add_library(armd_time_text STATIC time_text.cpp)
target_link_libraries(armd_time_text PUBLIC armd_common)
armd_warnings(armd_time_text)
