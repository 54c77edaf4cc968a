/* The platform importer of issue 24: a C importer of an FMU's Co-Simulation binary, FMI 2.0 or
 * FMI 3.0, built for each platform we ship (gcc for linux64, x86_64-w64-mingw32-gcc for win64,
 * aarch64-linux-gnu-gcc for aarch64) and run there (natively, under Wine, under QEMU user mode)
 * by `cargo xtask cross-test`. It loads the binary as an importer would (dlopen or LoadLibrary),
 * with no Rust or Python in the process, and prints what the FMU computed so that the run can be
 * compared with the linux64 run of the same arguments.
 *
 *   importer fmi2|fmi3 LIBRARY RESOURCES TOKEN STEPS H [int=VR:VALUE] [real=VR:VALUE]
 *            [input=VR:AMPLITUDE] out=VR,VR,...
 *
 * RESOURCES is what the FMU gets as its resources (FMI 2.0: the fmuResourceLocation URI; FMI
 * 3.0: the resourcePath, a native path ending in a separator), TOKEN the GUID or instantiation
 * token. int= and real= set Integer (Int32) and Real (Float64) variables before initialization;
 * input= drives a doublet (+AMPLITUDE for the second tenth of the run, -AMPLITUDE for the third);
 * out= are the Real outputs printed after every step.
 *
 * The run: instantiate, a refused instantiation (wrong token), the parameters, initialize (the
 * rotorcraft trims), STEPS steps of H with the doublet, printing "k y1 y2 ..." after step k (each
 * output as the 16 hex digits of its IEEE 754 bits, exact whatever the C runtime's printf).
 * Halfway, the FMU state is taken and serialized; at the end it is deserialized and set, and
 * the second half is run again: its outputs must be bit for bit those of the first pass. Then
 * the misuse cases (a step that does not start at the FMU's time, a NaN input, an unknown value
 * reference, initialization mode while stepping), each answered with an error. Any unexpected
 * status exits 1 with a line "importer: ..." on stderr; the last line on stdout is
 * "importer: ok ...". */

#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(Library lib, const char *name) { return (void *)GetProcAddress(lib, name); }
static void library_error(const char *path) {
    fprintf(stderr, "importer: cannot load %s (error %lu)\n", path, (unsigned long)GetLastError());
}
#else
#include <dlfcn.h>
typedef void *Library;
static Library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(Library lib, const char *name) { return dlsym(lib, name); }
static void library_error(const char *path) {
    fprintf(stderr, "importer: cannot load %s: %s\n", path, dlerror());
}
#endif

typedef unsigned int Vr;
typedef int Status;
enum { ST_OK = 0, ST_WARNING = 1, ST_DISCARD = 2, ST_ERROR = 3 };
#define MAX_OUT 64

static Library lib;
static int version; /* 2 or 3 */
static unsigned long messages, error_messages;

static void *load(const char *name) {
    void *f = symbol(lib, name);
    if (!f) {
        fprintf(stderr, "importer: %s not exported\n", name);
        exit(1);
    }
    return f;
}

static void fail(const char *what, long at, Status s) {
    fprintf(stderr, "importer: %s failed at %ld with status %d\n", what, at, s);
    exit(1);
}

#define EXPECT(call, ok, at)                                                                   \
    do {                                                                                       \
        Status s_ = (call);                                                                    \
        if (!(ok)) fail(#call, (long)(at), s_);                                                \
    } while (0)

/* ---- FMI 2.0 ---- */
typedef void (*Logger2)(void *, const char *, Status, const char *, const char *, ...);
typedef struct {
    Logger2 logger;
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, Status);
    void *env;
} Callbacks2;

static void logger2(void *env, const char *name, Status status, const char *category,
                    const char *format, ...) {
    (void)env;
    (void)name;
    (void)category;
    (void)format;
    messages++;
    if (status >= ST_ERROR) error_messages++;
}
static const Callbacks2 callbacks2 = {logger2, calloc, free, NULL, NULL};

static void *(*Instantiate2)(const char *, int, const char *, const char *, const Callbacks2 *,
                             int, int);
static Status (*SetupExperiment2)(void *, int, double, double, int, double);
static Status (*EnterInit2)(void *);
static Status (*ExitInit2)(void *);
static Status (*DoStep2)(void *, double, double, int);
static Status (*GetReal2)(void *, const Vr *, size_t, double *);
static Status (*SetReal2)(void *, const Vr *, size_t, const double *);
static Status (*SetInteger2)(void *, const Vr *, size_t, const int *);
static Status (*GetState2)(void *, void **);
static Status (*SetState2)(void *, void *);
static Status (*FreeState2)(void *, void **);
static Status (*StateSize2)(void *, void *, size_t *);
static Status (*Serialize2)(void *, void *, char *, size_t);
static Status (*Deserialize2)(void *, const char *, size_t, void **);
static Status (*Terminate2)(void *);
static void (*FreeInstance2)(void *);

/* ---- FMI 3.0 ---- */
typedef void (*Logger3)(void *, Status, const char *, const char *);
static void logger3(void *env, Status status, const char *category, const char *message) {
    (void)env;
    (void)category;
    (void)message;
    messages++;
    if (status >= ST_ERROR) error_messages++;
}
static void *(*Instantiate3)(const char *, const char *, const char *, bool, bool, bool, bool,
                             const Vr *, size_t, void *, Logger3, void *);
static Status (*EnterInit3)(void *, bool, double, double, bool, double);
static Status (*ExitInit3)(void *);
static Status (*DoStep3)(void *, double, double, bool, bool *, bool *, bool *, double *);
static Status (*GetFloat64)(void *, const Vr *, size_t, double *, size_t);
static Status (*SetFloat64)(void *, const Vr *, size_t, const double *, size_t);
static Status (*SetInt32)(void *, const Vr *, size_t, const int *, size_t);
static Status (*GetState3)(void *, void **);
static Status (*SetState3)(void *, void *);
static Status (*FreeState3)(void *, void **);
static Status (*StateSize3)(void *, void *, size_t *);
static Status (*Serialize3)(void *, void *, unsigned char *, size_t);
static Status (*Deserialize3)(void *, const unsigned char *, size_t, void **);
static Status (*Terminate3)(void *);
static void (*FreeInstance3)(void *);

#define LOAD2(var, name) *(void **)(&var) = load("fmi2" name)
#define LOAD3(var, name) *(void **)(&var) = load("fmi3" name)

static void load_all(void) {
    if (version == 2) {
        LOAD2(Instantiate2, "Instantiate");
        LOAD2(SetupExperiment2, "SetupExperiment");
        LOAD2(EnterInit2, "EnterInitializationMode");
        LOAD2(ExitInit2, "ExitInitializationMode");
        LOAD2(DoStep2, "DoStep");
        LOAD2(GetReal2, "GetReal");
        LOAD2(SetReal2, "SetReal");
        LOAD2(SetInteger2, "SetInteger");
        LOAD2(GetState2, "GetFMUstate");
        LOAD2(SetState2, "SetFMUstate");
        LOAD2(FreeState2, "FreeFMUstate");
        LOAD2(StateSize2, "SerializedFMUstateSize");
        LOAD2(Serialize2, "SerializeFMUstate");
        LOAD2(Deserialize2, "DeSerializeFMUstate");
        LOAD2(Terminate2, "Terminate");
        LOAD2(FreeInstance2, "FreeInstance");
    } else {
        LOAD3(Instantiate3, "InstantiateCoSimulation");
        LOAD3(EnterInit3, "EnterInitializationMode");
        LOAD3(ExitInit3, "ExitInitializationMode");
        LOAD3(DoStep3, "DoStep");
        LOAD3(GetFloat64, "GetFloat64");
        LOAD3(SetFloat64, "SetFloat64");
        LOAD3(SetInt32, "SetInt32");
        LOAD3(GetState3, "GetFMUState");
        LOAD3(SetState3, "SetFMUState");
        LOAD3(FreeState3, "FreeFMUState");
        LOAD3(StateSize3, "SerializedFMUStateSize");
        LOAD3(Serialize3, "SerializeFMUState");
        LOAD3(Deserialize3, "DeserializeFMUState");
        LOAD3(Terminate3, "Terminate");
        LOAD3(FreeInstance3, "FreeInstance");
    }
}

/* The version-neutral calls the run makes. */
static void *instantiate(const char *resources, const char *token) {
    if (version == 2) return Instantiate2("importer", 1, token, resources, &callbacks2, 0, 0);
    return Instantiate3("importer", token, resources, false, false, false, false, NULL, 0, NULL,
                        logger3, NULL);
}
static Status enter_init(void *c) {
    if (version == 2) {
        Status s = SetupExperiment2(c, 0, 0.0, 0.0, 0, 0.0);
        return s > ST_WARNING ? s : EnterInit2(c);
    }
    return EnterInit3(c, false, 0.0, 0.0, false, 0.0);
}
static Status exit_init(void *c) { return version == 2 ? ExitInit2(c) : ExitInit3(c); }
static Status do_step(void *c, double t, double h) {
    bool event = false, terminate = false, early = false;
    double last = 0.0;
    if (version == 2) return DoStep2(c, t, h, 1);
    return DoStep3(c, t, h, true, &event, &terminate, &early, &last);
}
static Status get_real(void *c, const Vr *vr, size_t n, double *v) {
    return version == 2 ? GetReal2(c, vr, n, v) : GetFloat64(c, vr, n, v, n);
}
static Status set_real(void *c, const Vr *vr, size_t n, const double *v) {
    return version == 2 ? SetReal2(c, vr, n, v) : SetFloat64(c, vr, n, v, n);
}
static Status set_int(void *c, const Vr *vr, size_t n, const int *v) {
    return version == 2 ? SetInteger2(c, vr, n, v) : SetInt32(c, vr, n, v, n);
}
static Status get_state(void *c, void **s) { return version == 2 ? GetState2(c, s) : GetState3(c, s); }
static Status set_state(void *c, void *s) { return version == 2 ? SetState2(c, s) : SetState3(c, s); }
static Status free_state(void *c, void **s) {
    return version == 2 ? FreeState2(c, s) : FreeState3(c, s);
}
static Status state_size(void *c, void *s, size_t *n) {
    return version == 2 ? StateSize2(c, s, n) : StateSize3(c, s, n);
}
static Status serialize(void *c, void *s, char *bytes, size_t n) {
    return version == 2 ? Serialize2(c, s, bytes, n) : Serialize3(c, s, (unsigned char *)bytes, n);
}
static Status deserialize(void *c, const char *bytes, size_t n, void **s) {
    return version == 2 ? Deserialize2(c, bytes, n, s)
                        : Deserialize3(c, (const unsigned char *)bytes, n, s);
}
static Status terminate(void *c) { return version == 2 ? Terminate2(c) : Terminate3(c); }
static void free_instance(void *c) {
    if (version == 2)
        FreeInstance2(c);
    else
        FreeInstance3(c);
}

/* The run's arguments. */
static Vr int_vr[8], real_vr[8], out_vr[MAX_OUT], input_vr;
static int int_value[8], n_int, n_real, has_input;
static double real_value[8], amplitude;
static size_t n_out;

static void parse_option(const char *arg) {
    if (!strncmp(arg, "int=", 4) && n_int < 8) {
        if (sscanf(arg + 4, "%u:%d", &int_vr[n_int], &int_value[n_int]) != 2) goto bad;
        n_int++;
    } else if (!strncmp(arg, "real=", 5) && n_real < 8) {
        if (sscanf(arg + 5, "%u:%lf", &real_vr[n_real], &real_value[n_real]) != 2) goto bad;
        n_real++;
    } else if (!strncmp(arg, "input=", 6)) {
        if (sscanf(arg + 6, "%u:%lf", &input_vr, &amplitude) != 2) goto bad;
        has_input = 1;
    } else if (!strncmp(arg, "out=", 4)) {
        const char *p = arg + 4;
        while (*p && n_out < MAX_OUT) {
            out_vr[n_out++] = (Vr)strtoul(p, (char **)&p, 10);
            if (*p == ',') p++;
            else if (*p) goto bad;
        }
    } else {
        goto bad;
    }
    return;
bad:
    fprintf(stderr, "importer: cannot read the option %s\n", arg);
    exit(2);
}

static double doublet(long k, long steps) {
    if (!has_input) return 0.0;
    if (k >= steps / 10 && k < 2 * steps / 10) return amplitude;
    if (k >= 2 * steps / 10 && k < 3 * steps / 10) return -amplitude;
    return 0.0;
}

/* Steps first..last-1 from time first*h; the outputs after each into y (rows of n_out). */
static void run(void *c, long first, long last, long steps, double h, double *y, int print) {
    long k;
    size_t i;
    for (k = first; k < last; k++) {
        double t = k * h, u = doublet(k, steps);
        if (has_input) EXPECT(set_real(c, &input_vr, 1, &u), s_ == ST_OK, k);
        EXPECT(do_step(c, t, h), s_ == ST_OK, k);
        EXPECT(get_real(c, out_vr, n_out, y + k * n_out), s_ == ST_OK, k);
        for (i = 0; i < n_out; i++)
            if (!isfinite(y[k * n_out + i])) fail("a finite output", k, ST_OK);
        if (print) {
            printf("%ld", k + 1);
            for (i = 0; i < n_out; i++) {
                uint64_t bits;
                memcpy(&bits, &y[k * n_out + i], sizeof bits);
                printf(" %016" PRIx64, bits);
            }
            printf("\n");
        }
    }
}

int main(int argc, char **argv) {
    const char *library, *resources, *token;
    long steps, half, k;
    double h, *y, *again, nan = NAN, v;
    void *c, *state = NULL, *restored = NULL;
    size_t size = 0, i;
    char *bytes;
    Vr unknown = 99999;
    int a;

    if (argc < 8 || (strcmp(argv[1], "fmi2") && strcmp(argv[1], "fmi3"))) {
        fprintf(stderr, "usage: importer fmi2|fmi3 LIBRARY RESOURCES TOKEN STEPS H "
                        "[int=VR:VALUE] [real=VR:VALUE] [input=VR:AMPLITUDE] out=VR,...\n");
        return 2;
    }
    version = argv[1][3] - '0';
    library = argv[2];
    resources = argv[3];
    token = argv[4];
    steps = atol(argv[5]);
    h = atof(argv[6]);
    for (a = 7; a < argc; a++) parse_option(argv[a]);
    if (steps < 4 || !(h > 0) || n_out == 0) {
        fprintf(stderr, "importer: need STEPS >= 4, H > 0 and out=\n");
        return 2;
    }
    lib = open_library(library);
    if (!lib) {
        library_error(library);
        return 1;
    }
    load_all();

    if (instantiate(resources, "{not-the-token}")) fail("a refused instantiation", 0, ST_OK);
    c = instantiate(resources, token);
    if (!c) fail("instantiation", 0, -1);
    if (n_int) EXPECT(set_int(c, int_vr, n_int, int_value), s_ == ST_OK, 0);
    if (n_real) EXPECT(set_real(c, real_vr, n_real, real_value), s_ == ST_OK, 0);
    EXPECT(enter_init(c), s_ == ST_OK, 0);
    EXPECT(exit_init(c), s_ <= ST_WARNING, 0);

    y = calloc((size_t)steps * n_out, sizeof *y);
    again = calloc((size_t)steps * n_out, sizeof *again);
    half = steps / 2;
    run(c, 0, half, steps, h, y, 1);
    EXPECT(get_state(c, &state), s_ == ST_OK, half);
    EXPECT(state_size(c, state, &size), s_ == ST_OK, half);
    bytes = malloc(size);
    EXPECT(serialize(c, state, bytes, size), s_ == ST_OK, half);
    EXPECT(free_state(c, &state), s_ == ST_OK, half);
    run(c, half, steps, steps, h, y, 1);

    /* Back to the middle through the serialized bytes; the second half again. */
    EXPECT(deserialize(c, bytes, size, &restored), s_ == ST_OK, steps);
    EXPECT(set_state(c, restored), s_ == ST_OK, steps);
    EXPECT(free_state(c, &restored), s_ == ST_OK, steps);
    run(c, half, steps, steps, h, again, 0);
    for (k = half; k < steps; k++)
        for (i = 0; i < n_out; i++)
            if (memcmp(&y[k * n_out + i], &again[k * n_out + i], sizeof(double)))
                fail("the restored FMU state's rerun (bit for bit)", k, ST_OK);
    bytes[size / 2] ^= 0x04; /* a damaged state is refused */
    EXPECT(deserialize(c, bytes, size, &restored), s_ == ST_ERROR, steps);
    free(bytes);

    /* Misuse, each answered with an error and the instance still usable. */
    EXPECT(do_step(c, 1e6, h), s_ == ST_ERROR, steps);
    if (has_input) EXPECT(set_real(c, &input_vr, 1, &nan), s_ == ST_ERROR, steps);
    EXPECT(get_real(c, &unknown, 1, &v), s_ == ST_ERROR, steps);
    EXPECT(enter_init(c), s_ == ST_ERROR, steps);
    EXPECT(do_step(c, steps * h, h), s_ == ST_OK, steps);
    EXPECT(terminate(c), s_ == ST_OK, steps);
    free_instance(c);
    free(y);
    free(again);
    printf("importer: ok fmi%d, %ld steps, FMU state restored bit for bit, %lu log messages "
           "(%lu errors)\n",
           version, steps, messages, error_messages);
    return 0;
}
