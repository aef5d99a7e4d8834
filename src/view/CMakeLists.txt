# wearlab_view: the trial viewer page and the study report page (docs/viewer.md). web/'s page
# files are embedded into the library; three.js too when the viewer is enabled (WEARLAB_VIEWER):
# `npm ci` installs web/package-lock.json's pinned three into the build folder and its module
# build is embedded, so every page inlines it and opens without network or server.
set(view_generated ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc)
set(view_web_files ${PROJECT_SOURCE_DIR}/web/viewer.html ${PROJECT_SOURCE_DIR}/web/viewer.js
  ${PROJECT_SOURCE_DIR}/web/viewer.css)
set(three_js "")
set(three_version "")
if(WEARLAB_HAVE_VIEWER)
  set(npm_dir ${CMAKE_BINARY_DIR}/web)
  set(three_js ${npm_dir}/node_modules/three/build/three.module.min.js)
  file(READ ${PROJECT_SOURCE_DIR}/web/package-lock.json lock_json)
  string(REGEX MATCH "\"node_modules/three\": {[^}]*\"version\": \"([^\"]+)\"" three_entry "${lock_json}")
  set(three_version "${CMAKE_MATCH_1}")
  if(NOT three_version)
    message(FATAL_ERROR "web/package-lock.json pins no version of three")
  endif()
  file(MAKE_DIRECTORY ${npm_dir})
  add_custom_command(OUTPUT ${three_js}
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/web/package.json
      ${PROJECT_SOURCE_DIR}/web/package-lock.json ${npm_dir}
    COMMAND ${WEARLAB_NPM} ci --prefer-offline --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${three_js}
    WORKING_DIRECTORY ${npm_dir}
    DEPENDS ${PROJECT_SOURCE_DIR}/web/package.json ${PROJECT_SOURCE_DIR}/web/package-lock.json
    COMMENT "npm ci: three.js ${three_version} for the trial viewer"
    VERBATIM)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/package-lock.json)
endif()
add_custom_command(OUTPUT ${view_generated}
  COMMAND ${CMAKE_COMMAND} -DOUT=${view_generated} -DWEB_DIR=${PROJECT_SOURCE_DIR}/web
    -DTHREE_JS=${three_js} -DTHREE_VERSION=${three_version}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${view_web_files} ${three_js} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "embedding the viewer's page files"
  VERBATIM)

add_library(wearlab_view STATIC
  base64.cc
  trace_table.cc
  viewer_scene.cc
  viewer_page.cc
  csv_table.cc
  report_page.cc
  ${view_generated}
)
# three.module.min.js is one long string literal
set_source_files_properties(${view_generated} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
target_include_directories(wearlab_view PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wearlab_view PUBLIC wearlab_aibo wearlab_physics wearlab_io nlohmann_json::nlohmann_json
  PRIVATE wearlab_warnings)
