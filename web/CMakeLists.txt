# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# The live map (web/map): the page, and mqtt.js's browser bundle with its licence, fetched
# from the npm registry at build time: the version and the tarball's SHA-256 are pinned here,
# so what is shipped is exactly what was reviewed. Offline, point BEHAVE_MQTT_JS_TARBALL at
# a copy of the tarball, or turn BEHAVE_BUILD_WEB_MAP off.
option(BEHAVE_BUILD_WEB_MAP "build the browser map (fetches mqtt.js from the npm registry)" ON)
if(NOT BEHAVE_BUILD_WEB_MAP)
  return()
endif()
set(BEHAVE_NPM_REGISTRY "https://registry.npmjs.org" CACHE STRING "the npm registry")
set(BEHAVE_MQTT_JS_TARBALL "" CACHE FILEPATH "mqtt.js's npm tarball, instead of fetching it")
set(mqtt_js_version 5.17.0)
set(mqtt_js_sha256 5bd045ae3e7890ac36c15a148a500f3b7925d424e180fc9eddb481ab72de8009)

set(map ${CMAKE_CURRENT_BINARY_DIR}/map)
set(vendored ${map}/vendor/mqtt.min.js ${map}/vendor/LICENSE-mqtt.js.md)
add_custom_command(OUTPUT ${vendored}
  COMMAND ${CMAKE_COMMAND} -DVERSION=${mqtt_js_version} -DSHA256=${mqtt_js_sha256}
          -DREGISTRY=${BEHAVE_NPM_REGISTRY} -DTARBALL=${BEHAVE_MQTT_JS_TARBALL}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/npm -DOUT=${map}/vendor
          -P ${CMAKE_CURRENT_SOURCE_DIR}/vendor_mqtt_js.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vendor_mqtt_js.cmake
  COMMENT "Vendoring mqtt.js ${mqtt_js_version} from the npm registry")
set(page)
foreach(file index.html map.js)
  add_custom_command(OUTPUT ${map}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/map/${file} ${map}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/map/${file})
  list(APPEND page ${map}/${file})
endforeach()
add_custom_target(web_map ALL DEPENDS ${vendored} ${page})
install(DIRECTORY ${map}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/behave/web/map)
