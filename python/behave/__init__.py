# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
"""A client for behaved's socket API (api/PROTOCOL.md), standard library only.

    import behave
    with behave.connect() as robot:
        print(robot.status()["mode"])
        robot.mode("manual")
        robot.drive(100, 100, for_s=1.0)
        for message in robot.watch(rate_hz=5):
            print(message["class"], message.get("pose"))
"""

from behave.client import (
    BehaveError,
    Client,
    ConnectError,
    ConnectionClosed,
    PermissionDenied,
    ProtocolError,
    RequestError,
    connect,
    default_socket_path,
)

__all__ = [
    "BehaveError",
    "Client",
    "ConnectError",
    "ConnectionClosed",
    "PermissionDenied",
    "ProtocolError",
    "RequestError",
    "connect",
    "default_socket_path",
]
__version__ = "0.1.0"
