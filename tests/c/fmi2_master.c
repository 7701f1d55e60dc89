/* A minimal FMI 2.0 Co-Simulation master in C, for the tests: loads each unit's shared library
 * from an extracted FMU with dlopen, sets start values, initialises, and runs a Gauss-Seidel
 * loop at a fixed step (connections copied in the order given, then every unit steps), printing
 * the watched values after every step. Only the FMI 2.0 C API is used, as any C master would.
 *
 * Usage: fmi2_master STOP STEP COMMAND...
 *   unit NAME DIRECTORY IDENTIFIER GUID   a unit (later commands refer to it by its index, 0 first)
 *   set r|i|b|s VR VALUE                  a start value of the latest unit
 *   connect r|i|b FROM VR TO VR           a connection between two units' variables
 *   watch r|i|b UNIT VR                   a value printed after every step
 * Exit status 0 when every step returned fmi2OK, 1 otherwise (the failing step is reported).
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
    void (*logger)(void *, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
    const char *name;
    void *library;
    fmi2Component component;
    fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    fmi2Status (*setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*enter)(fmi2Component);
    fmi2Status (*exit_)(fmi2Component);
    fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*set_integer)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *);
    fmi2Status (*set_boolean)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Boolean *);
    fmi2Status (*set_string)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2String *);
    fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*get_integer)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *);
    fmi2Status (*get_boolean)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *);
    fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*terminate)(fmi2Component);
    void (*free_instance)(fmi2Component);
} Unit;

typedef struct {
    char kind;
    int from, to;
    fmi2ValueReference from_vr, to_vr;
} Connection;

enum { MAX_ITEMS = 64 };
static Unit units[MAX_ITEMS];
static int unit_count;
static Connection connections[MAX_ITEMS];
static int connection_count;
static Connection watches[MAX_ITEMS]; /* from = unit, from_vr = the variable */
static int watch_count;

static void logger(void *environment, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String format, ...) {
    va_list arguments;
    (void)environment;
    fprintf(stderr, "[%s] %s status %d: ", instance, category, (int)status);
    va_start(arguments, format);
    vfprintf(stderr, format, arguments);
    va_end(arguments);
    fputc('\n', stderr);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void *symbol(Unit *unit, const char *name) {
    void *address = dlsym(unit->library, name);
    if (!address) {
        fprintf(stderr, "%s: no symbol %s\n", unit->name, name);
        exit(2);
    }
    return address;
}

static void check(fmi2Status status, const Unit *unit, const char *call) {
    if (status != fmi2OK) {
        fprintf(stderr, "%s: %s returned status %d\n", unit->name, call, (int)status);
        exit(1);
    }
}

static void load(Unit *unit, const char *name, const char *directory, const char *identifier,
                 const char *guid) {
    char path[4096], resources[4096];
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", directory, identifier);
    snprintf(resources, sizeof resources, "file://%s/resources", directory);
    unit->name = name;
    unit->library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!unit->library) {
        fprintf(stderr, "%s: %s\n", name, dlerror());
        exit(2);
    }
    unit->instantiate = symbol(unit, "fmi2Instantiate");
    unit->setup = symbol(unit, "fmi2SetupExperiment");
    unit->enter = symbol(unit, "fmi2EnterInitializationMode");
    unit->exit_ = symbol(unit, "fmi2ExitInitializationMode");
    unit->set_real = symbol(unit, "fmi2SetReal");
    unit->set_integer = symbol(unit, "fmi2SetInteger");
    unit->set_boolean = symbol(unit, "fmi2SetBoolean");
    unit->set_string = symbol(unit, "fmi2SetString");
    unit->get_real = symbol(unit, "fmi2GetReal");
    unit->get_integer = symbol(unit, "fmi2GetInteger");
    unit->get_boolean = symbol(unit, "fmi2GetBoolean");
    unit->do_step = symbol(unit, "fmi2DoStep");
    unit->terminate = symbol(unit, "fmi2Terminate");
    unit->free_instance = symbol(unit, "fmi2FreeInstance");
    unit->component = unit->instantiate(name, fmi2CoSimulation, guid, resources, &callbacks, 0, 0);
    if (!unit->component) {
        fprintf(stderr, "%s: fmi2Instantiate failed\n", name);
        exit(1);
    }
    check(unit->setup(unit->component, 0, 0.0, 0.0, 0, 0.0), unit, "fmi2SetupExperiment");
    check(unit->enter(unit->component), unit, "fmi2EnterInitializationMode");
}

static void set(Unit *unit, char kind, fmi2ValueReference vr, const char *value) {
    fmi2Real real = atof(value);
    fmi2Integer integer = atoi(value);
    switch (kind) {
    case 'r': check(unit->set_real(unit->component, &vr, 1, &real), unit, "fmi2SetReal"); break;
    case 'i': check(unit->set_integer(unit->component, &vr, 1, &integer), unit, "fmi2SetInteger"); break;
    case 'b': check(unit->set_boolean(unit->component, &vr, 1, &integer), unit, "fmi2SetBoolean"); break;
    default: check(unit->set_string(unit->component, &vr, 1, &value), unit, "fmi2SetString"); break;
    }
}

/* Copies (or, with `to` < 0, prints) one value. */
static void transfer(const Connection *c, int print) {
    Unit *from = &units[c->from], *to = print ? NULL : &units[c->to];
    fmi2Real real;
    fmi2Integer integer;
    if (c->kind == 'r') {
        check(from->get_real(from->component, &c->from_vr, 1, &real), from, "fmi2GetReal");
        if (print) printf(" %.17g", real);
        else check(to->set_real(to->component, &c->to_vr, 1, &real), to, "fmi2SetReal");
    } else {
        fmi2Status status = c->kind == 'i'
            ? from->get_integer(from->component, &c->from_vr, 1, &integer)
            : from->get_boolean(from->component, &c->from_vr, 1, &integer);
        check(status, from, "fmi2GetInteger/Boolean");
        if (print) printf(" %d", integer);
        else if (c->kind == 'i') check(to->set_integer(to->component, &c->to_vr, 1, &integer), to, "fmi2SetInteger");
        else check(to->set_boolean(to->component, &c->to_vr, 1, &integer), to, "fmi2SetBoolean");
    }
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s STOP STEP COMMAND...\n", argv[0]);
        return 2;
    }
    double stop = atof(argv[1]), step = atof(argv[2]);
    for (int i = 3; i < argc;) {
        const char *command = argv[i];
        if (!strcmp(command, "unit") && i + 4 < argc && unit_count < MAX_ITEMS) {
            load(&units[unit_count++], argv[i + 1], argv[i + 2], argv[i + 3], argv[i + 4]);
            i += 5;
        } else if (!strcmp(command, "set") && i + 3 < argc && unit_count > 0) {
            set(&units[unit_count - 1], argv[i + 1][0], (fmi2ValueReference)atoi(argv[i + 2]), argv[i + 3]);
            i += 4;
        } else if (!strcmp(command, "connect") && i + 5 < argc && connection_count < MAX_ITEMS) {
            connections[connection_count++] = (Connection){argv[i + 1][0], atoi(argv[i + 2]), atoi(argv[i + 4]),
                                                           (fmi2ValueReference)atoi(argv[i + 3]),
                                                           (fmi2ValueReference)atoi(argv[i + 5])};
            i += 6;
        } else if (!strcmp(command, "watch") && i + 3 < argc && watch_count < MAX_ITEMS) {
            watches[watch_count++] = (Connection){argv[i + 1][0], atoi(argv[i + 2]), -1,
                                                  (fmi2ValueReference)atoi(argv[i + 3]), 0};
            i += 4;
        } else {
            fprintf(stderr, "bad command at argument %d: %s\n", i, command);
            return 2;
        }
    }
    for (int u = 0; u < unit_count; u++)
        check(units[u].exit_(units[u].component), &units[u], "fmi2ExitInitializationMode");
    long steps = (long)(stop / step + 0.5);
    for (long k = 0; k < steps; k++) {
        for (int c = 0; c < connection_count; c++) transfer(&connections[c], 0);
        for (int u = 0; u < unit_count; u++)
            check(units[u].do_step(units[u].component, k * step, step, 1), &units[u], "fmi2DoStep");
        printf("%.6f", (k + 1) * step);
        for (int w = 0; w < watch_count; w++) transfer(&watches[w], 1);
        putchar('\n');
    }
    for (int u = 0; u < unit_count; u++) {
        check(units[u].terminate(units[u].component), &units[u], "fmi2Terminate");
        units[u].free_instance(units[u].component);
    }
    return 0;
}
