# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# behave_add_plugin(<name> <sources>...): a behaviour plugin as behaved loads it, <name>.so
# with no "lib" prefix, exporting nothing but its descriptor (BEHAVE_PLUGIN does that).
# The linker's version script (plugin.map) keeps every other symbol local, std:: templates
# included, which -fvisibility=hidden alone does not.
set(BEHAVE_PLUGIN_VERSION_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/plugin.map")
function(behave_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                        LINK_DEPENDS ${BEHAVE_PLUGIN_VERSION_SCRIPT})
  target_link_options(${name} PRIVATE "LINKER:--version-script=${BEHAVE_PLUGIN_VERSION_SCRIPT}")
  target_link_libraries(${name} PRIVATE behave::sdk)
endfunction()
