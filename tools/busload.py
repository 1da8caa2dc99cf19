#!/usr/bin/env python3
"""CAN FD bus-load budget of the protocol at its nominal rates (sf_protocol.yaml rate_hz).

Frame time model (11-bit ID, FD frame, bit-rate switch), worst-case stuffing:
  nominal phase: SOF + ID(11) + RRS + IDE + FDF + res + BRS = 17 bits (+ up to 4 stuff bits),
                 CRC delimiter, ACK slot + delimiter, EOF (7), intermission (3): 13 bits
  data phase:    ESI + DLC(4) + 8*len (+ 1 stuff bit per 4), stuff count (4),
                 CRC 17 (len <= 16) or 21 bits, fixed stuff bits 5 or 6
Usage: busload.py [--nominal 1e6] [--data 5e6] [--raw {none,one,all}]
"""
import argparse
import math
import sys

from sf_protocol import FEET
from sf_protocol.generated import ContactHint, FootState, Heartbeat, RawAdc, RawImu, TimeSync


def frame_time_s(length_bytes, nominal_bps=1e6, data_bps=5e6):
    """Worst-case transmission time of one CAN FD frame with BRS, in seconds."""
    nominal_bits = 17 + 4 + 13
    payload_bits = 1 + 4 + 8 * length_bytes
    crc_bits = 17 if length_bytes <= 16 else 21
    fixed_stuff = 5 if length_bytes <= 16 else 6
    data_bits = payload_bits + math.floor((payload_bits - 1) / 4) + 4 + crc_bits + fixed_stuff
    return nominal_bits / nominal_bps + data_bits / data_bps


def budget(raw="none", nominal_bps=1e6, data_bps=5e6):
    """Rows (message, count, rate_hz, length, load fraction) for the foot bus."""
    messages = [(FootState, len(FEET)), (Heartbeat, len(FEET)), (TimeSync, 1), (ContactHint, 1)]
    feet = {"none": 0, "one": 1, "all": len(FEET)}[raw]
    if feet:
        messages += [(RawImu, feet), (RawAdc, feet)]
    rows = [(m.__name__, count, float(m.RATE_HZ), m.BYTES) for m, count in messages]
    return [(n, c, r, l, c * r * frame_time_s(l, nominal_bps, data_bps)) for n, c, r, l in rows]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nominal", type=float, default=1e6, help="nominal bit rate, bit/s")
    parser.add_argument("--data", type=float, default=5e6, help="data bit rate, bit/s")
    parser.add_argument("--raw", choices=("none", "one", "all"), default="none",
                        help="feet streaming raw IMU (1 kHz) and ADC (400 Hz) diagnostics")
    args = parser.parse_args()
    rows = budget(args.raw, args.nominal, args.data)
    print(f"{'message':<12} {'frames':>6} {'rate Hz':>8} {'bytes':>5} {'us/frame':>9} {'load %':>7}")
    for name, count, rate, length, load in rows:
        print(f"{name:<12} {count:>6} {rate:>8.0f} {length:>5} "
              f"{1e6 * frame_time_s(length, args.nominal, args.data):>9.1f} {100 * load:>7.2f}")
    print(f"{'total':<12} {'':>6} {'':>8} {'':>5} {'':>9} {100 * sum(r[-1] for r in rows):>7.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
