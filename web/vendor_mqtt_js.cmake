# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# cmake -DVERSION= -DSHA256= -DREGISTRY= -DTARBALL= -DWORK= -DOUT= -P vendor_mqtt_js.cmake:
# mqtt.js's npm tarball (fetched, or TARBALL), checked against SHA256, and its browser bundle
# and licence copied to OUT.
set(tgz ${WORK}/mqtt-${VERSION}.tgz)
if(TARBALL)
  configure_file(${TARBALL} ${tgz} COPYONLY)
elseif(NOT EXISTS ${tgz})
  file(DOWNLOAD ${REGISTRY}/mqtt/-/mqtt-${VERSION}.tgz ${tgz} STATUS status TLS_VERIFY ON
       TIMEOUT 120)
  list(GET status 0 code)
  if(NOT code EQUAL 0)
    file(REMOVE ${tgz})
    list(GET status 1 why)
    message(FATAL_ERROR "cannot fetch mqtt.js ${VERSION} from ${REGISTRY}: ${why}\n"
                        "(offline: -DBEHAVE_MQTT_JS_TARBALL=FILE, or -DBEHAVE_BUILD_WEB_MAP=OFF)")
  endif()
endif()
file(SHA256 ${tgz} got)
if(NOT got STREQUAL SHA256)
  file(REMOVE ${tgz})
  message(FATAL_ERROR "mqtt.js ${VERSION}: SHA-256 ${got}, expected ${SHA256}")
endif()
file(REMOVE_RECURSE ${WORK}/unpacked)
file(ARCHIVE_EXTRACT INPUT ${tgz} DESTINATION ${WORK}/unpacked
     PATTERNS package/dist/mqtt.min.js package/LICENSE.md)
file(MAKE_DIRECTORY ${OUT})
file(COPY_FILE ${WORK}/unpacked/package/dist/mqtt.min.js ${OUT}/mqtt.min.js)
file(COPY_FILE ${WORK}/unpacked/package/LICENSE.md ${OUT}/LICENSE-mqtt.js.md)
