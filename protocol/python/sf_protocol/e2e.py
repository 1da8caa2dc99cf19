"""End-to-end protection: rolling counter (byte 0) and CRC-16/CCITT-FALSE (bytes 1-2, little
endian) over the CAN ID (2 bytes LE), byte 0 and bytes 3..end. Mirrors protocol/c/e2e.c."""

HEADER_BYTES = 3
MAX_COUNTER_STEP = 4


def crc16_ccitt(data, crc=0xFFFF):
    """CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0)."""
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


def e2e_crc(can_id, frame):
    header = bytes((can_id & 0xFF, (can_id >> 8) & 0xFF, frame[0]))
    return crc16_ccitt(bytes(frame[HEADER_BYTES:]), crc16_ccitt(header))


def e2e_protect(can_id, frame, counter):
    """Returns a copy of ``frame`` with counter and CRC written into bytes 0..2."""
    out = bytearray(frame)
    out[0] = counter & 0xFF
    crc = e2e_crc(can_id, out)
    out[1], out[2] = crc & 0xFF, crc >> 8
    return bytes(out)


class E2eReceiver:
    """Counter state of one CAN ID: accepts steps 1..MAX_COUNTER_STEP (mod 256)."""

    def __init__(self):
        self.last_counter = None
        self.lost_frames = 0

    def check(self, can_id, frame):
        """Returns "ok", "length", "crc", "repeated" or "counter_jump"."""
        if len(frame) < HEADER_BYTES:
            return "length"
        if frame[1] | (frame[2] << 8) != e2e_crc(can_id, frame):
            return "crc"
        counter = frame[0]
        if self.last_counter is None:
            self.last_counter = counter
            return "ok"
        step = (counter - self.last_counter) & 0xFF
        self.last_counter = counter
        if step == 0:
            return "repeated"
        if step > MAX_COUNTER_STEP:
            return "counter_jump"
        self.lost_frames += step - 1
        return "ok"
