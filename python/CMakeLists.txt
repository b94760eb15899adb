# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# python3-behave: the socket API's Python client (standard library only) and its example.
set(BEHAVE_PYTHON_DIR lib/python3/dist-packages
    CACHE STRING "where the behave Python package goes, under the prefix (Debian's python3 path)")
install(DIRECTORY behave DESTINATION ${BEHAVE_PYTHON_DIR} COMPONENT python
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(FILES examples/drive_square.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/python3-behave/examples COMPONENT python)
