# SPDX-License-Identifier: GPL-3.0-or-later
# The front-end of `tiltrotor report` (web/): `npm ci` into the build tree, esbuild bundles web/src/ into
# one report.js + report.css, and web/embed.mjs turns them into a C++ source compiled into the CLI.
# Each step reruns only when its inputs change (package*.json for npm ci; web/src/* for the bundle).
# Defines TILTROTOR_REPORT_BUNDLE_SOURCE (the generated .cpp).
find_program(TILTROTOR_NODE node)
find_program(TILTROTOR_NPM npm)
if(NOT TILTROTOR_NODE OR NOT TILTROTOR_NPM)
  message(FATAL_ERROR "tiltrotor report needs Node.js (node) and npm at build time to bundle its web front-end: "
                      "install them (Debian: `apt-get install nodejs npm`; scripts/setup.sh does it) or configure "
                      "with -DTILTROTOR_BUILD_REPORT=OFF to build without `tiltrotor report`.")
endif()
set(_web_src ${PROJECT_SOURCE_DIR}/web)
set(_web_bin ${PROJECT_BINARY_DIR}/web)
file(MAKE_DIRECTORY ${_web_bin})
# npm ci into build/web/node_modules (a copy of package.json + the lock file beside it).
set(_npm_stamp ${_web_bin}/node_modules/.package-lock.json)
add_custom_command(
  OUTPUT ${_npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_web_src}/package.json ${_web_src}/package-lock.json ${_web_bin}
  COMMAND ${TILTROTOR_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${_npm_stamp}
  DEPENDS ${_web_src}/package.json ${_web_src}/package-lock.json
  WORKING_DIRECTORY ${_web_bin}
  COMMENT "npm ci (web front-end of tiltrotor report)"
  VERBATIM)
file(GLOB _web_sources CONFIGURE_DEPENDS ${_web_src}/src/*.js ${_web_src}/src/*.css)
# NODE_PATH lets esbuild resolve `three` and `uplot` from build/web/node_modules for sources in web/src.
add_custom_command(
  OUTPUT ${_web_bin}/report.js ${_web_bin}/report.css
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${_web_bin}/node_modules
          ${_web_bin}/node_modules/.bin/esbuild ${_web_src}/src/main.js
          --bundle --minify --format=iife --target=es2020 --charset=ascii --legal-comments=eof
          --log-level=warning --outfile=${_web_bin}/report.js
  DEPENDS ${_npm_stamp} ${_web_sources}
  COMMENT "esbuild: web/src -> report.js + report.css"
  VERBATIM)
set(TILTROTOR_REPORT_BUNDLE_SOURCE ${_web_bin}/report_bundle.cpp)
add_custom_command(
  OUTPUT ${TILTROTOR_REPORT_BUNDLE_SOURCE}
  COMMAND ${TILTROTOR_NODE} ${_web_src}/embed.mjs ${_web_bin}/report.js ${_web_bin}/report.css ${TILTROTOR_REPORT_BUNDLE_SOURCE}
  DEPENDS ${_web_bin}/report.js ${_web_bin}/report.css ${_web_src}/embed.mjs
  COMMENT "Embedding the report bundle into the CLI"
  VERBATIM)
