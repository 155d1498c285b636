/* libFuzzer harness: msspice diff's table reader on any file. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include "../../util/csv.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[] = "/tmp/msspice-fuzz-csv-XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0) return 0;
    if (write(fd, data, size) != (ssize_t)size) { close(fd); unlink(path); return 0; }
    close(fd);
    FILE *err = fopen("/dev/null", "w");
    ms_table t = {0};
    ms_table_read(&t, path, err);
    ms_table_free(&t);   /* after a failure too: what was read so far */
    if (err) fclose(err);
    unlink(path);
    return 0;
}
