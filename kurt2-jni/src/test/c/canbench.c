/*
 * The C side of the SocketCAN throughput benchmark: the same loop as SocketCanThroughput (Java,
 * through the JNI shim): N frames written on one raw socket bound to IFACE and read back on a
 * second one, one at a time (write, then read), timed with CLOCK_MONOTONIC.
 * Usage: canbench IFACE N   -- prints "c frames/s <rate>".
 */
#include <errno.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

static int open_can(const char *ifname) {
    int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        perror("socket");
        exit(1);
    }
    struct ifreq ifr;
    memset(&ifr, 0, sizeof ifr);
    strncpy(ifr.ifr_name, ifname, IFNAMSIZ - 1);
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        perror("SIOCGIFINDEX");
        exit(1);
    }
    struct sockaddr_can addr = { .can_family = AF_CAN, .can_ifindex = ifr.ifr_ifindex };
    if (bind(fd, (struct sockaddr *) &addr, sizeof addr) < 0) {
        perror("bind");
        exit(1);
    }
    return fd;
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: canbench IFACE N\n");
        return 2;
    }
    long n = atol(argv[2]);
    int tx = open_can(argv[1]);
    int rx = open_can(argv[1]);
    struct can_frame out = { .can_id = 0x009, .can_dlc = 8 };
    struct can_frame in;
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (long i = 0; i < n; i++) {
        out.data[0] = (unsigned char) i;
        if (write(tx, &out, sizeof out) != sizeof out) {
            perror("write");
            return 1;
        }
        if (read(rx, &in, sizeof in) != sizeof in) {
            perror("read");
            return 1;
        }
        if (in.data[0] != (unsigned char) i) {
            fprintf(stderr, "frame %ld out of order\n", i);
            return 1;
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    double s = (double) (b.tv_sec - a.tv_sec) + (double) (b.tv_nsec - a.tv_nsec) / 1e9;
    printf("c frames/s %.0f\n", (double) n / s);
    return 0;
}
