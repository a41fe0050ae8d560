/* The FMI 2.0 logger callback for the tests. fmi2CallbackLogger is C-variadic, which Rust
 * cannot define, so this shim formats the message with vsnprintf and hands every argument
 * (componentEnvironment, instanceName, status, category, the format itself and the formatted
 * text) to a sink that the Rust side installs once. */

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*schuler_tests_sink)(void *env, const char *instance_name, unsigned int status,
                                   const char *category, const char *format,
                                   const char *message);

static schuler_tests_sink sink = NULL;

void schuler_tests_set_sink(schuler_tests_sink f) { sink = f; }

void schuler_tests_logger(void *env, const char *instance_name, unsigned int status,
                          const char *category, const char *format, ...) {
    char *message = NULL;
    if (format != NULL) {
        va_list args;
        va_start(args, format);
        int n = vsnprintf(NULL, 0, format, args);
        va_end(args);
        if (n >= 0) {
            message = malloc((size_t)n + 1);
            if (message != NULL) {
                va_start(args, format);
                vsnprintf(message, (size_t)n + 1, format, args);
                va_end(args);
            }
        }
    }
    if (sink != NULL) {
        sink(env, instance_name, status, category, format, message);
    }
    free(message);
}
