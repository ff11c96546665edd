/*
 * The floor under durable adds: how many TrajectorySets a second this machine's file system takes
 * in the project's layout when nothing else is done — no RMI, no XML encoding, no journal, no
 * force. Each set is what ApplicationSpacesModuleFileWriter.writeTrajectorySet leaves: a hidden
 * folder in the space folder, one folder per trajectory holding its trajectory.xml, renamed to the
 * set's name. W writer processes share one space folder, as the module's threads do.
 *
 *   layout <space folder (made, must not exist)> <sets per writer> <writers> <trajectories> <bytes>
 *
 * Prints one RESULT line: wall seconds, sets per second, and the writers' user and system CPU
 * seconds per set. The space folder is left for the caller to remove.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static void fail(const char *what, const char *path) {
    fprintf(stderr, "layout: %s %s: %s\n", what, path, strerror(errno));
    exit(1);
}

static void writer(const char *space, int id, int sets, int trajectories, const char *data, size_t bytes) {
    char tmp[4096], dir[4096], file[4096], final[4096];
    for (int i = 0; i < sets; i++) {
        snprintf(tmp, sizeof tmp, "%s/.new-%d-%d", space, id, i);
        if (mkdir(tmp, 0755) != 0) fail("cannot create folder", tmp);
        for (int k = 0; k < trajectories; k++) {
            snprintf(dir, sizeof dir, "%s/channel %d", tmp, k);
            if (mkdir(dir, 0755) != 0) fail("cannot create folder", dir);
            snprintf(file, sizeof file, "%s/trajectory.xml", dir);
            int fd = open(file, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
            if (fd < 0) fail("cannot create", file);
            for (size_t done = 0; done < bytes;) {
                ssize_t w = write(fd, data + done, bytes - done);
                if (w < 0) fail("cannot write", file);
                done += (size_t) w;
            }
            if (close(fd) != 0) fail("cannot close", file);
        }
        snprintf(final, sizeof final, "%s/s%d-%d", space, id, i);
        if (rename(tmp, final) != 0) fail("cannot rename", tmp);
    }
}

int main(int argc, char **argv) {
    if (argc != 6) {
        fprintf(stderr, "usage: layout <space folder> <sets per writer> <writers> <trajectories> <bytes>\n");
        return 2;
    }
    const char *space = argv[1];
    int sets = atoi(argv[2]), writers = atoi(argv[3]), trajectories = atoi(argv[4]);
    size_t bytes = (size_t) atol(argv[5]);
    if (sets < 1 || writers < 1 || trajectories < 1) {
        fprintf(stderr, "layout: sets, writers and trajectories must be at least 1\n");
        return 2;
    }
    if (mkdir(space, 0755) != 0) fail("cannot create folder", space);
    char *data = malloc(bytes + 1);
    if (data == NULL) return 1;
    memset(data, 'x', bytes);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int w = 0; w < writers; w++) {
        pid_t p = fork();
        if (p < 0) fail("cannot fork for", space);
        if (p == 0) {
            writer(space, w, sets, trajectories, data, bytes);
            _exit(0);
        }
    }
    int failed = 0;
    for (int w = 0; w < writers; w++) {
        int status;
        if (wait(&status) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) failed = 1;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (failed) return 1;
    struct rusage ru;
    getrusage(RUSAGE_CHILDREN, &ru);
    double wall = (t1.tv_sec - t0.tv_sec) + (t1.tv_nsec - t0.tv_nsec) / 1e9;
    double total = (double) sets * writers;
    double user = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec / 1e6;
    double sys = ru.ru_stime.tv_sec + ru.ru_stime.tv_usec / 1e6;
    printf("RESULT layout writers=%d sets=%.0f trajectories=%d bytes=%zu wall_s=%.3f sets_per_s=%.0f "
           "user_us_per_set=%.1f sys_us_per_set=%.1f\n",
           writers, total, trajectories, bytes, wall, total / wall, user / total * 1e6, sys / total * 1e6);
    return 0;
}
