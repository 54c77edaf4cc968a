/* A libm that is not glibc's, for deriving the win64 bound of `cargo xtask cross-test`: preloaded
 * (LD_PRELOAD) into the linux64 importer, it returns every result of the math functions the FMU
 * binaries import (nm -D: acos asin atan2 cos exp hypot pow sin sincos tan) moved by one unit in
 * the last place, up or down as a hash of the argument's bits decides: a deterministic model of
 * a C runtime whose functions are correctly rounded to within 1 ulp but round differently from
 * glibc's. What that does to the outputs over a run is what a different libm does. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

static double moved(double r, double x) {
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    bits *= 0x9E3779B97F4A7C15ull;
    if (!isfinite(r) || r == 0.0) return r;
    return nextafter(r, (bits >> 63) ? INFINITY : -INFINITY);
}

#define ONE(name)                                                                              \
    double name(double x) {                                                                    \
        static double (*real)(double);                                                         \
        if (!real) *(void **)(&real) = dlsym(RTLD_NEXT, #name);                                \
        return moved(real(x), x);                                                              \
    }
#define TWO(name)                                                                              \
    double name(double x, double y) {                                                          \
        static double (*real)(double, double);                                                 \
        if (!real) *(void **)(&real) = dlsym(RTLD_NEXT, #name);                                \
        return moved(real(x, y), x + y);                                                       \
    }

ONE(sin)
ONE(cos)
ONE(tan)
ONE(asin)
ONE(acos)
ONE(exp)
TWO(atan2)
TWO(pow)
TWO(hypot)

/* Through glibc's own sin and cos, not ours: a compiler would turn sin(x), cos(x) back into
 * a call of sincos (build with -fno-builtin as well). */
void sincos(double x, double *s, double *c) {
    static double (*real_sin)(double), (*real_cos)(double);
    if (!real_sin) *(void **)(&real_sin) = dlsym(RTLD_NEXT, "sin");
    if (!real_cos) *(void **)(&real_cos) = dlsym(RTLD_NEXT, "cos");
    *s = moved(real_sin(x), x);
    *c = moved(real_cos(x), x);
}
