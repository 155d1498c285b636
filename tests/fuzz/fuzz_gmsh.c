/* libFuzzer harness: the Gmsh reader on any file. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include "../../fea/gmsh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[] = "/tmp/msspice-fuzz-msh-XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0) return 0;
    if (write(fd, data, size) != (ssize_t)size) { close(fd); unlink(path); return 0; }
    close(fd);
    fea_mesh m = {0};
    char err[512];
    fea_gmsh_read(path, &m, err, sizeof err);
    fea_mesh_free(&m);
    unlink(path);
    return 0;
}
