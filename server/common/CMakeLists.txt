add_library(armd_common INTERFACE)
target_include_directories(armd_common INTERFACE ${PROJECT_SOURCE_DIR}/server)
target_compile_features(armd_common INTERFACE cxx_std_20)
