"""The messages of an MCAP file cut off mid-write (a recorder killed, a full disk), read in file order up to the damage.

rosbags reads an MCAP from its summary at the end, so a file without one cannot be opened at all. Here the records
are walked from the start (MCAP spec: opcode u8, length u64 LE, content); chunks are decompressed as far as their
bytes go ('' or zstd streamed; lz4 only when whole). Plain Python, no rclpy.
"""
from __future__ import annotations

import struct
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

MAGIC = b'\x89MCAP0\r\n'
SCHEMA, CHANNEL, MESSAGE, CHUNK, DATA_END, FOOTER = 0x03, 0x04, 0x05, 0x06, 0x0F, 0x02


@dataclass
class Salvage:
    messages: list[tuple[str, str, int, bytes]]   # (topic, message type, log time ns, CDR bytes), file order
    complete: bool                                 # the whole data section was read (no damage found)


class _Cursor:
    def __init__(self, data: bytes, pos: int = 0) -> None:
        self.data, self.pos = data, pos

    def take(self, n: int) -> bytes:
        if self.pos + n > len(self.data):
            raise EOFError
        out = self.data[self.pos:self.pos + n]
        self.pos += n
        return out

    def u16(self) -> int:
        return int(struct.unpack('<H', self.take(2))[0])

    def u32(self) -> int:
        return int(struct.unpack('<I', self.take(4))[0])

    def u64(self) -> int:
        return int(struct.unpack('<Q', self.take(8))[0])

    def string(self) -> str:
        return self.take(self.u32()).decode('utf-8', 'replace')


def _records(data: bytes, on_record: Callable[[int, bytes], bool]) -> None:
    """Hand each record of `data` to `on_record` (until it returns False); stop at the first cut-off one."""
    cursor = _Cursor(data)
    while cursor.pos < len(data):
        try:
            opcode, length = cursor.take(1)[0], cursor.u64()
        except EOFError:
            return
        content = data[cursor.pos:cursor.pos + length]
        cursor.pos += length
        if len(content) < length:
            if opcode == CHUNK:
                on_record(opcode, content)  # a cut-off chunk: the records it still holds
            return
        if not on_record(opcode, content):
            return


def _chunk_records(content: bytes) -> bytes:
    """The uncompressed records of a chunk, as many as its (possibly cut-off) bytes give."""
    c = _Cursor(content)
    c.u64(), c.u64()        # message start and end time
    size, _crc = c.u64(), c.u32()
    compression = c.string()
    length = c.u64()
    body = content[c.pos:c.pos + length]
    if compression == '':
        return body
    if compression == 'zstd':
        try:
            from compression import zstd
        except ImportError:
            from backports import zstd
        try:
            return bytes(zstd.ZstdDecompressor().decompress(body, max_length=size))
        except Exception:  # noqa: BLE001 - a cut-off frame: keep what decompressed (nothing, for this decoder)
            return b''
    if compression == 'lz4' and len(body) == length:
        import lz4.frame
        return bytes(lz4.frame.decompress(body))
    return b''


def salvage(path: Path) -> Salvage:
    data = path.read_bytes()
    if not data.startswith(MAGIC):
        return Salvage([], False)
    schemas: dict[int, str] = {}
    channels: dict[int, tuple[str, str]] = {}
    messages: list[tuple[str, str, int, bytes]] = []
    state = {'ended': False}

    def on_record(opcode: int, content: bytes) -> bool:
        c = _Cursor(content)
        try:
            if opcode == SCHEMA:
                schema_id = c.u16()
                schemas[schema_id] = c.string()
            elif opcode == CHANNEL:
                channel_id, schema_id, topic = c.u16(), c.u16(), c.string()
                channels[channel_id] = (topic, schemas.get(schema_id, ''))
            elif opcode == MESSAGE:
                channel_id, _seq, log_time, _publish = c.u16(), c.u32(), c.u64(), c.u64()
                if channel_id in channels:
                    topic, msgtype = channels[channel_id]
                    messages.append((topic, msgtype, log_time, content[c.pos:]))
            elif opcode == CHUNK:
                _records(_chunk_records(content), on_record)
            elif opcode in (DATA_END, FOOTER):
                state['ended'] = True
                return False
        except EOFError:
            pass   # a record too short for its own fields: skip it
        return True

    _records(data[8:], on_record)
    return Salvage(messages, state['ended'])
