/*
 * The SocketCAN C API of the Kurt2 shim (socketcan.h): sockets, frames, errno. No JNI here.
 */
#define _GNU_SOURCE
#include "socketcan.h"

#include <errno.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>

/* SO_RCVBUFFORCE where permitted (root, CAP_NET_ADMIN), else SO_RCVBUF (capped by rmem_max). */
static int set_receive_buffer(int fd, int bytes) {
    int value = bytes;
    if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &value, sizeof value) < 0
            && setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &value, sizeof value) < 0) {
        return -errno;
    }
    return 0;
}

int k2can_open(const char *ifname, int receive_buffer, const char **operation) {
    int err;
    struct ifreq ifr;
    struct sockaddr_can addr;
    int one = 1;
    int fd = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (fd < 0) {
        *operation = "socket(PF_CAN, SOCK_RAW, CAN_RAW)";
        return -errno;
    }
    memset(&ifr, 0, sizeof ifr);
    if (strlen(ifname) >= IFNAMSIZ) {
        *operation = "interface name";
        err = -ENAMETOOLONG;
        goto fail;
    }
    strncpy(ifr.ifr_name, ifname, IFNAMSIZ - 1);
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        *operation = "ioctl(SIOCGIFINDEX)";
        err = -errno;
        goto fail;
    }
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    /* A down interface accepts bind but fails every send: say so at open, with its errno. */
    if (ioctl(fd, SIOCGIFFLAGS, &ifr) < 0) {
        *operation = "ioctl(SIOCGIFFLAGS)";
        err = -errno;
        goto fail;
    }
    if (!(ifr.ifr_flags & IFF_UP)) {
        *operation = "open (interface is down)";
        err = -ENETDOWN;
        goto fail;
    }
    if (receive_buffer > 0 && (err = set_receive_buffer(fd, receive_buffer)) < 0) {
        *operation = "setsockopt(SO_RCVBUF)";
        goto fail;
    }
    if (bind(fd, (struct sockaddr *) &addr, sizeof addr) < 0) {
        *operation = "bind";
        err = -errno;
        goto fail;
    }
    /* The kernel's count of frames dropped on a full receive queue comes with each frame. */
    if (setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one) < 0) {
        *operation = "setsockopt(SO_RXQ_OVFL)";
        err = -errno;
        goto fail;
    }
    return fd;
fail:
    close(fd);
    return err;
}

int k2can_set_receive_buffer(int fd, int bytes, const char **operation) {
    int err = set_receive_buffer(fd, bytes);
    if (err < 0) {
        *operation = "setsockopt(SO_RCVBUF)";
        return err;
    }
    int granted = 0;
    socklen_t len = sizeof granted;
    if (getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &granted, &len) < 0) {
        *operation = "getsockopt(SO_RCVBUF)";
        return -errno;
    }
    return granted;
}

int k2can_set_raw_option(int fd, int option, int value) {
    return setsockopt(fd, SOL_CAN_RAW, option, &value, sizeof value) < 0 ? -errno : 0;
}

int k2can_set_error_filter(int fd, uint32_t mask) {
    can_err_mask_t m = (can_err_mask_t) mask;
    return setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &m, sizeof m) < 0 ? -errno : 0;
}

int k2can_set_filters(int fd, const struct can_filter *filters, size_t n) {
    /* Zero filters = receive nothing (the kernel's meaning of an empty filter list). */
    return setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters, (socklen_t) (n * sizeof *filters)) < 0 ? -errno : 0;
}

int k2can_send(int fd, const struct can_frame *frame) {
    for (;;) {
        ssize_t w = write(fd, frame, sizeof *frame);
        if (w == (ssize_t) sizeof *frame) {
            return 0;
        }
        if (w >= 0) {
            return -EIO;
        }
        if (errno != EINTR) {
            return -errno;
        }
    }
}

/* Milliseconds left of timeout_ms since start (0 when spent). */
static int remaining_ms(const struct timespec *start, int timeout_ms) {
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    long spent = (now.tv_sec - start->tv_sec) * 1000L + (now.tv_nsec - start->tv_nsec) / 1000000L;
    return spent >= timeout_ms ? 0 : (int) (timeout_ms - spent);
}

int k2can_receive(int fd, struct can_frame *frame, uint32_t *dropped, int timeout_ms, const char **operation) {
    struct pollfd p = { .fd = fd, .events = POLLIN };
    struct timespec start;
    clock_gettime(CLOCK_MONOTONIC, &start);
    int remaining = timeout_ms;
    for (;;) {
        int r = poll(&p, 1, remaining < 0 ? -1 : remaining);
        if (r == 0) {
            return 0;
        }
        if (r < 0) {
            if (errno != EINTR) {
                *operation = "poll";
                return -errno;
            }
            if (timeout_ms >= 0) {
                remaining = remaining_ms(&start, timeout_ms);
            }
            continue;
        }
        if (p.revents & (POLLERR | POLLNVAL)) {
            int err = EBADF;
            if (p.revents & POLLERR) {
                socklen_t len = sizeof err;
                if (getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) < 0 || err == 0) {
                    err = EIO;
                }
            }
            *operation = "poll";
            return -err;
        }
        struct iovec iov = { .iov_base = frame, .iov_len = sizeof *frame };
        char control[CMSG_SPACE(sizeof(uint32_t))];
        struct msghdr msg = { .msg_iov = &iov, .msg_iovlen = 1, .msg_control = control,
                .msg_controllen = sizeof control };
        ssize_t n = recvmsg(fd, &msg, 0);
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN) {
                continue;
            }
            *operation = "read";
            return -errno;
        }
        if (n != (ssize_t) sizeof *frame) {
            *operation = "read (short CAN frame)";
            return -EIO;
        }
        for (struct cmsghdr *c = CMSG_FIRSTHDR(&msg); c != NULL; c = CMSG_NXTHDR(&msg, c)) {
            if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
                memcpy(dropped, CMSG_DATA(c), sizeof *dropped);
            }
        }
        if (frame->can_dlc > CAN_MAX_DLEN) {
            frame->can_dlc = CAN_MAX_DLEN;
        }
        return 1;
    }
}

int k2can_close(int fd) {
    return close(fd) < 0 && errno != EINTR ? -errno : 0;
}

int k2can_errno_of(const char *name) {
    for (int e = 1; e < 4096; e++) {
        const char *n = strerrorname_np(e);
        if (n != NULL && strcmp(n, name) == 0) {
            return e;
        }
    }
    return -1;
}
