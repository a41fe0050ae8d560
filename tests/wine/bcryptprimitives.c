/* A stand-in for Windows' bcryptprimitives.dll, which Wine 8 lacks: Rust's standard library
 * imports ProcessPrng from it (Windows 10 and later have it). Placed beside the test's
 * executable under Wine only, never shipped: it fills the buffer from RtlGenRandom
 * (SystemFunction036 of advapi32), Wine's own random source. The FMUs draw no randomness
 * from it for what they compute (their noise is seeded).
 *
 * x86_64-w64-mingw32-gcc -shared -O2 -o bcryptprimitives.dll bcryptprimitives.c -ladvapi32
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG n = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, n))
            return FALSE;
        data += n;
        length -= n;
    }
    return TRUE;
}
