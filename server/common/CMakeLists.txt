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
