# Rewrites the checksum of a cache entry (util/diskcache.c: XXH3 64 over
# every byte before its last eight, by Debian's libxxhash), so that a test
# can forge an entry whose checksum holds: python3 tests/cli/cache_sum.py FILE
import ctypes, struct, sys
xxh = ctypes.CDLL("libxxhash.so.0")
xxh.XXH3_64bits.restype = ctypes.c_uint64
xxh.XXH3_64bits.argtypes = [ctypes.c_char_p, ctypes.c_size_t]
b = bytearray(open(sys.argv[1], 'rb').read())
b[-8:] = struct.pack('<Q', xxh.XXH3_64bits(bytes(b[:-8]), len(b) - 8))
open(sys.argv[1], 'wb').write(b)
