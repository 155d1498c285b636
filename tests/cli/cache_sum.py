# Rewrites the checksum of a cache entry (util/diskcache.c: FNV-1a 64 over
# every byte before its last eight), so that a test can forge an entry whose
# checksum holds: python3 tests/cli/cache_sum.py FILE
import struct, sys
b = bytearray(open(sys.argv[1], 'rb').read())
h = 1469598103934665603
for c in bytes(b[:-8]):
    h = ((h ^ c) * 1099511628211) & 0xffffffffffffffff
b[-8:] = struct.pack('<Q', h)
open(sys.argv[1], 'wb').write(b)
