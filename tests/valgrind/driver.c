/* The memory-check driver of issue 6: loads the packaged FMU binary with dlopen, as a C importer
 * would, and runs it under valgrind memcheck (`cargo xtask valgrind`, a step of `cargo xtask
 * test`) with no Python or Rust test harness in the process.
 *
 *   driver SO RESOURCE_URI GUID cycles N  VR_N_V VR_STEP VR_INPUT VR_OUT_FIRST VR_OUT_LAST
 *   driver SO RESOURCE_URI GUID run SECONDS ...the same value references...
 *
 * cycles: N times instantiate, set N_V = 5 and a 5 ms internal step, trim, 10 steps of 0.01 s,
 * FMU states (get, serialize, deserialize, set, a damaged one, one left for fmi2FreeInstance to
 * free), a few rejected calls (each logs a message), terminate or reset, free; every 100th cycle
 * also a failed fmi2Instantiate. run: one instance for SECONDS s of simulated time at 0.01 s
 * with a collective doublet. Any unexpected status stops the driver with exit code 1; it prints
 * what it did as one line "driver: ...". */

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *Component;
typedef void *FmuState;
typedef unsigned int Vr;
typedef int Status;

enum { OK = 0, WARNING = 1, DISCARD = 2, ERROR = 3 };

typedef void (*Logger)(void *, const char *, Status, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, Status);
    void *env;
} Callbacks;

static unsigned long messages, error_messages;

static void logger(void *env, const char *name, Status status, const char *category,
                   const char *format, ...) {
    char text[4096];
    va_list ap;
    (void)env;
    (void)name;
    (void)category;
    va_start(ap, format);
    vsnprintf(text, sizeof text, format, ap);
    va_end(ap);
    messages++;
    if (status >= ERROR) error_messages++;
}

static Component (*Instantiate)(const char *, int, const char *, const char *, const Callbacks *,
                                int, int);
static void (*FreeInstance)(Component);
static Status (*SetupExperiment)(Component, int, double, double, int, double);
static Status (*EnterInitializationMode)(Component);
static Status (*ExitInitializationMode)(Component);
static Status (*Terminate)(Component);
static Status (*Reset)(Component);
static Status (*GetReal)(Component, const Vr *, size_t, double *);
static Status (*SetReal)(Component, const Vr *, size_t, const double *);
static Status (*SetInteger)(Component, const Vr *, size_t, const int *);
static Status (*DoStep)(Component, double, double, int);
static Status (*GetFMUstate)(Component, FmuState *);
static Status (*SetFMUstate)(Component, FmuState);
static Status (*FreeFMUstate)(Component, FmuState *);
static Status (*SerializedFMUstateSize)(Component, FmuState, size_t *);
static Status (*SerializeFMUstate)(Component, FmuState, char *, size_t);
static Status (*DeSerializeFMUstate)(Component, const char *, size_t, FmuState *);

static const char *resources, *guid;
static Vr vr_n_v, vr_step, vr_input, vr_out_first, vr_out_last;
static const Callbacks callbacks = {logger, calloc, free, NULL, NULL};

static void fail(const char *what, long at, Status s) {
    fprintf(stderr, "driver: %s failed at %ld with status %d\n", what, at, s);
    exit(1);
}

#define EXPECT(call, ok, at)                                                                   \
    do {                                                                                       \
        Status s_ = (call);                                                                    \
        if (!(ok)) fail(#call, (long)(at), s_);                                                \
    } while (0)

static void *load(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, "driver: %s not exported\n", name);
        exit(1);
    }
    return f;
}

#define LOAD(name) *(void **)(&name) = load(lib, "fmi2" #name)

static Component initialized(const char *name, long at) {
    Component c = Instantiate(name, 1, guid, resources, &callbacks, 0, 0);
    int n_v = 5;
    double step = 0.005;
    if (!c) fail("fmi2Instantiate", at, -1);
    EXPECT(SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), s_ == OK, at);
    EXPECT(SetInteger(c, &vr_n_v, 1, &n_v), s_ == OK, at);
    EXPECT(SetReal(c, &vr_step, 1, &step), s_ == OK, at);
    EXPECT(EnterInitializationMode(c), s_ == OK, at);
    EXPECT(ExitInitializationMode(c), s_ <= WARNING, at);
    return c;
}

/* One step and all outputs, which must be finite. */
static void step(Component c, double t, double h, long at) {
    double y[64];
    Vr vrs[64];
    size_t n = vr_out_last - vr_out_first + 1, i;
    if (n > 64) n = 64;
    for (i = 0; i < n; i++) vrs[i] = vr_out_first + (Vr)i;
    EXPECT(DoStep(c, t, h, 1), s_ == OK, at);
    EXPECT(GetReal(c, vrs, n, y), s_ == OK, at);
    for (i = 0; i < n; i++)
        if (!isfinite(y[i])) fail("a finite output", at, OK);
}

static void states(Component c, long at) {
    FmuState a = NULL, b = NULL, kept = NULL;
    size_t size = 0;
    char *bytes;
    EXPECT(GetFMUstate(c, &a), s_ == OK, at);
    EXPECT(SerializedFMUstateSize(c, a, &size), s_ == OK, at);
    bytes = malloc(size);
    EXPECT(SerializeFMUstate(c, a, bytes, size), s_ == OK, at);
    EXPECT(DeSerializeFMUstate(c, bytes, size, &b), s_ == OK, at);
    EXPECT(SetFMUstate(c, b), s_ == OK, at);
    bytes[size / 2] ^= 0x04; /* damaged: refused */
    EXPECT(DeSerializeFMUstate(c, bytes, size, &kept), s_ == ERROR, at);
    EXPECT(DeSerializeFMUstate(c, bytes, size / 3, &kept), s_ == ERROR, at);
    free(bytes);
    EXPECT(FreeFMUstate(c, &a), s_ == OK, at);
    if (at % 2) EXPECT(FreeFMUstate(c, &b), s_ == OK, at);
    /* else: b is left for fmi2FreeInstance */
    EXPECT(GetFMUstate(c, &kept), s_ == OK, at); /* also left to fmi2FreeInstance */
}

static void misuse(Component c, long at) {
    double nan = NAN, v[2];
    Vr unknown = 99999;
    EXPECT(DoStep(c, 1e6, 0.01, 1), s_ == ERROR, at);
    EXPECT(SetReal(c, &vr_input, 1, &nan), s_ == ERROR, at);
    EXPECT(GetReal(c, &unknown, 1, v), s_ == ERROR, at);
    EXPECT(EnterInitializationMode(c), s_ == ERROR, at);
}

int main(int argc, char **argv) {
    void *lib;
    long n, i, k;
    if (argc != 11 || (strcmp(argv[4], "cycles") && strcmp(argv[4], "run"))) {
        fprintf(stderr, "usage: driver SO RESOURCE_URI GUID cycles|run N VR_N_V VR_STEP "
                        "VR_INPUT VR_OUT_FIRST VR_OUT_LAST\n");
        return 2;
    }
    resources = argv[2];
    guid = argv[3];
    n = atol(argv[5]);
    vr_n_v = (Vr)atol(argv[6]);
    vr_step = (Vr)atol(argv[7]);
    vr_input = (Vr)atol(argv[8]);
    vr_out_first = (Vr)atol(argv[9]);
    vr_out_last = (Vr)atol(argv[10]);
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "driver: %s\n", dlerror());
        return 1;
    }
    LOAD(Instantiate);
    LOAD(FreeInstance);
    LOAD(SetupExperiment);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(Terminate);
    LOAD(Reset);
    LOAD(GetReal);
    LOAD(SetReal);
    LOAD(SetInteger);
    LOAD(DoStep);
    LOAD(GetFMUstate);
    LOAD(SetFMUstate);
    LOAD(FreeFMUstate);
    LOAD(SerializedFMUstateSize);
    LOAD(SerializeFMUstate);
    LOAD(DeSerializeFMUstate);

    if (!strcmp(argv[4], "cycles")) {
        for (i = 0; i < n; i++) {
            Component c = initialized("cycle", i);
            for (k = 0; k < 10; k++) step(c, k * 0.01, 0.01, i);
            states(c, i);
            misuse(c, i);
            if (i % 10 == 9) {
                EXPECT(Reset(c), s_ == OK, i);
            } else {
                EXPECT(Terminate(c), s_ == OK, i);
            }
            FreeInstance(c);
            if (i % 100 == 0) {
                Component bad = Instantiate("bad", 1, "{wrong}", resources, &callbacks, 0, 0);
                if (bad) fail("a refused fmi2Instantiate", i, OK);
            }
        }
        printf("driver: %ld cycles (instantiate, trim, 10 steps, FMU states, 4 rejected calls, "
               "free), %lu log messages (%lu errors)\n",
               n, messages, error_messages);
    } else {
        Component c = initialized("run", 0);
        long steps = (long)llround(n / 0.01);
        for (k = 0; k < steps; k++) {
            double t = k * 0.01, d = (t >= 1.0 && t < 2.0) ? 0.01 : (t >= 2.0 && t < 3.0) ? -0.01 : 0;
            EXPECT(SetReal(c, &vr_input, 1, &d), s_ == OK, k);
            step(c, t, 0.01, k);
        }
        EXPECT(Terminate(c), s_ == OK, steps);
        FreeInstance(c);
        printf("driver: %ld s simulated in %ld steps of 0.01 s, %lu log messages\n", n, steps,
               messages);
    }
    dlclose(lib);
    return 0;
}
