"""A small client of the Foxglove WebSocket protocol (subprotocol ``foxglove.sdk.v1``), written
from the protocol's specification for the live-server tests: JSON control messages, binary
message data, time, service responses and playback state, and publishing on client channels."""

from __future__ import annotations

import json
import struct
import time
from typing import Any, Callable

from websockets.sync.client import connect

SUBPROTOCOL = "foxglove.sdk.v1"


class FoxgloveClient:
    """One connection; :meth:`pump` reads what the server sends into the attributes."""

    def __init__(self, url: str, timeout: float = 20.0) -> None:
        self._connection = connect(url, subprotocols=[SUBPROTOCOL], open_timeout=timeout,
                                   max_size=2**27, close_timeout=1)
        self.ws = self._connection.__enter__()
        self.server_info: dict[str, Any] | None = None
        self.channels: dict[int, dict[str, Any]] = {}
        self.services: dict[str, dict[str, Any]] = {}
        self.parameters: dict[str, Any] = {}
        self.parameter_replies: dict[str, list[dict[str, Any]]] = {}
        self.statuses: list[dict[str, Any]] = []
        self.messages: list[tuple[int, int, bytes]] = []
        self.responses: dict[int, tuple[bool, Any]] = {}
        self.times: list[int] = []
        self.playback: list[tuple[int, int, float]] = []
        self._subs: dict[int, int] = {}
        self._next_sub = 1
        self._next_call = 1

    # -- reading -------------------------------------------------------------------------
    def _handle(self, msg: str | bytes) -> None:
        if isinstance(msg, str):
            m = json.loads(msg)
            op = m.get("op")
            if op == "serverInfo":
                self.server_info = m
            elif op == "advertise":
                for c in m["channels"]:
                    self.channels[c["id"]] = c
            elif op == "unadvertise":
                for i in m["channelIds"]:
                    self.channels.pop(i, None)
            elif op == "advertiseServices":
                for s in m["services"]:
                    self.services[s["name"]] = s
            elif op == "parameterValues":
                for p in m["parameters"]:
                    self.parameters[p["name"]] = p.get("value")
                if m.get("id"):
                    self.parameter_replies.setdefault(m["id"], []).extend(m["parameters"])
            elif op == "status":
                self.statuses.append(m)
            elif op == "serviceCallFailure":
                self.responses[m["callId"]] = (False, m["message"])
            return
        op = msg[0]
        if op == 1:
            sub, log_time = struct.unpack_from("<IQ", msg, 1)
            self.messages.append((sub, log_time, bytes(msg[13:])))
        elif op == 2:
            self.times.append(struct.unpack_from("<Q", msg, 1)[0])
        elif op == 3:
            _service, call, n = struct.unpack_from("<III", msg, 1)
            payload = bytes(msg[13 + n:])
            self.responses[call] = (True, json.loads(payload))
        elif op == 5:
            status, now, speed = struct.unpack_from("<BQf", msg, 1)
            self.playback.append((status, now, speed))

    def pump(self, until: Callable[[], bool] = lambda: False, timeout: float = 10.0) -> bool:
        """Reads messages until ``until()`` holds (True) or ``timeout`` seconds pass (False)."""
        end = time.monotonic() + timeout
        while not until():
            left = end - time.monotonic()
            if left <= 0:
                return False
            try:
                self._handle(self.ws.recv(timeout=min(left, 0.5)))
            except TimeoutError:
                continue
        return True

    # -- requests ------------------------------------------------------------------------
    def channel(self, topic: str) -> dict[str, Any]:
        self.pump(lambda: any(c["topic"] == topic for c in self.channels.values()))
        return next(c for c in self.channels.values() if c["topic"] == topic)

    def subscribe(self, topic: str) -> int:
        c = self.channel(topic)
        sub = self._next_sub
        self._next_sub += 1
        self._subs[sub] = c["id"]
        self.ws.send(json.dumps({"op": "subscribe",
                                 "subscriptions": [{"id": sub, "channelId": c["id"]}]}))
        return sub

    def received(self, sub: int) -> list[tuple[int, bytes]]:
        return [(t, p) for s, t, p in self.messages if s == sub]

    def get_parameters(self, request_id: str = "get") -> None:
        self.ws.send(json.dumps({"op": "getParameters", "parameterNames": [], "id": request_id}))

    def set_parameters(self, values: dict[str, Any], request_id: str) -> None:
        self.ws.send(json.dumps({"op": "setParameters", "id": request_id,
                                 "parameters": [{"name": k, "value": v} for k, v in values.items()]}))

    def call(self, service: str, request: dict[str, Any] | bytes) -> int:
        self.pump(lambda: service in self.services)
        s = self.services[service]
        call = self._next_call
        self._next_call += 1
        payload = request if isinstance(request, bytes) else json.dumps(request).encode()
        enc = b"json"
        self.ws.send(struct.pack("<BIII", 2, s["id"], call, len(enc)) + enc + payload)
        return call

    def reply(self, call: int, timeout: float = 10.0) -> tuple[bool, Any]:
        assert self.pump(lambda: call in self.responses, timeout), f"no answer to call {call}"
        return self.responses[call]

    def advertise(self, channel: int, topic: str, schema_name: str, encoding: str = "json") -> None:
        """Advertises a client channel to publish on (the server must offer clientPublish)."""
        self.ws.send(json.dumps({"op": "advertise", "channels": [
            {"id": channel, "topic": topic, "encoding": encoding, "schemaName": schema_name}]}))

    def publish(self, channel: int, payload: dict[str, Any] | bytes) -> None:
        data = payload if isinstance(payload, bytes) else json.dumps(payload).encode()
        self.ws.send(struct.pack("<BI", 1, channel) + data)

    def playback_control(self, pause: bool, speed: float, request_id: str) -> None:
        rid = request_id.encode()
        self.ws.send(struct.pack("<BBfBQI", 3, 1 if pause else 0, speed, 0, 0, len(rid)) + rid)

    def close(self) -> None:
        if self._connection is not None:
            self._connection.__exit__(None, None, None)
            self._connection = None
