include(GoogleTest)

# Where tests find their data: files made by the tests themselves, the models of Debian's
# assimp-testmodels and glmark2-data (installed by scripts/install-deps.sh), and the shared
# models beside the checkout (../shared/models, as CI lays it).
add_library(softgl_test_support INTERFACE)
target_include_directories(softgl_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(softgl_test_support INTERFACE
  SOFTGL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SOFTGL_SHARED_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models"
  SOFTGL_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output"
  SOFTGL_CLI_PATH="$<TARGET_FILE:softgl_cli>")
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/test-output")

# Test folders mirror src/ (plus apps/ for the command line).
foreach(dir core textbook shade texture vertex assembly clip cull output depth raster pipeline scene render picture
    apps gl)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
