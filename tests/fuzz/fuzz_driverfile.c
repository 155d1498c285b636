/* libFuzzer harness: the driver-file readers on any file. The first byte
 * picks the extension (.wdr, read as WinISD's whatever the content, or
 * .txt), the rest is the file. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include "../../io/driverfile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!size) return 0;
    int wdr = data[0] & 1;
    char path[64];
    snprintf(path, sizeof path, "/tmp/msspice-fuzz-drv-XXXXXX%s", wdr ? ".wdr" : ".txt");
    int fd = mkstemps(path, 4);
    if (fd < 0) return 0;
    if (write(fd, data + 1, size - 1) != (ssize_t)(size - 1)) { close(fd); unlink(path); return 0; }
    close(fd);
    static FILE *null;
    if (!null) null = fopen("/dev/null", "w");
    ms_diag d;
    ms_diag_init(&d);
    d.out = null;
    ms_driverfile df;
    ms_driverfile_read(&df, path, &d, NULL);
    ms_diag_free(&d);
    unlink(path);
    return 0;
}
