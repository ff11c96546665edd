/*
 * JNI shim over Linux SocketCAN raw sockets for macs.ofai.robot.kurt2.SocketCanNative.
 *
 * Small on purpose: sockets, frames, errno. Every failure becomes a
 * macs.ofai.robot.kurt2.CanException carrying the operation, the interface, errno, errno's
 * symbolic name and strerror's text; errno is saved before any JNI call can change it.
 * Frame identifiers cross the boundary in the kernel's encoding (CAN_EFF_FLAG, CAN_RTR_FLAG,
 * CAN_ERR_FLAG in the top bits), so Java and C agree without a second layout.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <jni.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>

#include "macs_ofai_robot_kurt2_SocketCanNative.h"

#define EXCEPTION_CLASS "macs/ofai/robot/kurt2/CanException"

/* Throws CanException(operation, interface, errno, errnoName, text); returns nothing. */
static void throw_errno(JNIEnv *env, const char *operation, const char *ifname, int err) {
    char text[256];
    const char *name = strerrorname_np(err);
    jclass cls = (*env)->FindClass(env, EXCEPTION_CLASS);
    if (cls == NULL) {
        return; /* NoClassDefFoundError is pending */
    }
    jmethodID ctor = (*env)->GetMethodID(env, cls, "<init>",
            "(Ljava/lang/String;Ljava/lang/String;ILjava/lang/String;Ljava/lang/String;)V");
    if (ctor == NULL) {
        return;
    }
    snprintf(text, sizeof text, "%s", strerror(err));
    jstring jop = (*env)->NewStringUTF(env, operation);
    jstring jif = ifname == NULL ? NULL : (*env)->NewStringUTF(env, ifname);
    jstring jname = (*env)->NewStringUTF(env, name == NULL ? "E?" : name);
    jstring jtext = (*env)->NewStringUTF(env, text);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    jobject ex = (*env)->NewObject(env, cls, ctor, jop, jif, (jint) err, jname, jtext);
    if (ex != NULL) {
        (*env)->Throw(env, (jthrowable) ex);
    }
}

/* Opens and binds; a positive receiveBuffer is applied before bind, so no frame meets the default queue. */
JNIEXPORT jint JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_open(JNIEnv *env, jclass cls,
        jstring jifname, jint receiveBuffer) {
    (void) cls;
    const char *ifname = (*env)->GetStringUTFChars(env, jifname, NULL);
    if (ifname == NULL) {
        return -1;
    }
    int err;
    int fd = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (fd < 0) {
        err = errno;
        throw_errno(env, "socket(PF_CAN, SOCK_RAW, CAN_RAW)", ifname, err);
        (*env)->ReleaseStringUTFChars(env, jifname, ifname);
        return -1;
    }
    struct ifreq ifr;
    memset(&ifr, 0, sizeof ifr);
    if (strlen(ifname) >= IFNAMSIZ) {
        close(fd);
        throw_errno(env, "interface name", ifname, ENAMETOOLONG);
        (*env)->ReleaseStringUTFChars(env, jifname, ifname);
        return -1;
    }
    strncpy(ifr.ifr_name, ifname, IFNAMSIZ - 1);
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        err = errno;
        close(fd);
        throw_errno(env, "ioctl(SIOCGIFINDEX)", ifname, err);
        (*env)->ReleaseStringUTFChars(env, jifname, ifname);
        return -1;
    }
    int index = ifr.ifr_ifindex;
    /* A down interface accepts bind but fails every send: say so at open, with its errno. */
    if (ioctl(fd, SIOCGIFFLAGS, &ifr) < 0) {
        err = errno;
        close(fd);
        throw_errno(env, "ioctl(SIOCGIFFLAGS)", ifname, err);
        (*env)->ReleaseStringUTFChars(env, jifname, ifname);
        return -1;
    }
    if (!(ifr.ifr_flags & IFF_UP)) {
        close(fd);
        throw_errno(env, "open (interface is down)", ifname, ENETDOWN);
        (*env)->ReleaseStringUTFChars(env, jifname, ifname);
        return -1;
    }
    if (receiveBuffer > 0) {
        int value = receiveBuffer;
        if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &value, sizeof value) < 0
                && setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &value, sizeof value) < 0) {
            err = errno;
            close(fd);
            throw_errno(env, "setsockopt(SO_RCVBUF)", ifname, err);
            (*env)->ReleaseStringUTFChars(env, jifname, ifname);
            return -1;
        }
    }
    struct sockaddr_can addr;
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = index;
    if (bind(fd, (struct sockaddr *) &addr, sizeof addr) < 0) {
        err = errno;
        close(fd);
        throw_errno(env, "bind", ifname, err);
        (*env)->ReleaseStringUTFChars(env, jifname, ifname);
        return -1;
    }
    /* The kernel's count of frames dropped on a full receive queue comes with each frame. */
    int one = 1;
    if (setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one) < 0) {
        err = errno;
        close(fd);
        throw_errno(env, "setsockopt(SO_RXQ_OVFL)", ifname, err);
        (*env)->ReleaseStringUTFChars(env, jifname, ifname);
        return -1;
    }
    (*env)->ReleaseStringUTFChars(env, jifname, ifname);
    return fd;
}

/* SO_RCVBUFFORCE where permitted (root, CAP_NET_ADMIN), else SO_RCVBUF (capped by rmem_max); the size granted. */
JNIEXPORT jint JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setReceiveBufferSize(JNIEnv *env, jclass cls,
        jint fd, jint bytes) {
    (void) cls;
    int value = bytes;
    if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &value, sizeof value) < 0
            && setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &value, sizeof value) < 0) {
        int err = errno;
        throw_errno(env, "setsockopt(SO_RCVBUF)", NULL, err);
        return -1;
    }
    int granted = 0;
    socklen_t len = sizeof granted;
    if (getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &granted, &len) < 0) {
        int err = errno;
        throw_errno(env, "getsockopt(SO_RCVBUF)", NULL, err);
        return -1;
    }
    return granted;
}

static void set_int_option(JNIEnv *env, jint fd, int option, int value, const char *what) {
    if (setsockopt(fd, SOL_CAN_RAW, option, &value, sizeof value) < 0) {
        int err = errno;
        throw_errno(env, what, NULL, err);
    }
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setLoopback(JNIEnv *env, jclass cls,
        jint fd, jboolean on) {
    (void) cls;
    set_int_option(env, fd, CAN_RAW_LOOPBACK, on ? 1 : 0, "setsockopt(CAN_RAW_LOOPBACK)");
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setReceiveOwnMessages(JNIEnv *env,
        jclass cls, jint fd, jboolean on) {
    (void) cls;
    set_int_option(env, fd, CAN_RAW_RECV_OWN_MSGS, on ? 1 : 0, "setsockopt(CAN_RAW_RECV_OWN_MSGS)");
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setErrorFilter(JNIEnv *env, jclass cls,
        jint fd, jint mask) {
    (void) cls;
    can_err_mask_t m = (can_err_mask_t) mask;
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &m, sizeof m) < 0) {
        int err = errno;
        throw_errno(env, "setsockopt(CAN_RAW_ERR_FILTER)", NULL, err);
    }
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setFilters(JNIEnv *env, jclass cls,
        jint fd, jintArray jids, jintArray jmasks) {
    (void) cls;
    jsize n = (*env)->GetArrayLength(env, jids);
    if ((*env)->GetArrayLength(env, jmasks) != n) {
        throw_errno(env, "setsockopt(CAN_RAW_FILTER): ids and masks differ in length", NULL, EINVAL);
        return;
    }
    struct can_filter *filters = NULL;
    if (n > 0) {
        filters = calloc((size_t) n, sizeof *filters);
        if (filters == NULL) {
            throw_errno(env, "setsockopt(CAN_RAW_FILTER)", NULL, ENOMEM);
            return;
        }
        jint *ids = (*env)->GetIntArrayElements(env, jids, NULL);
        jint *masks = (*env)->GetIntArrayElements(env, jmasks, NULL);
        for (jsize i = 0; i < n; i++) {
            filters[i].can_id = (canid_t) ids[i];
            filters[i].can_mask = (canid_t) masks[i];
        }
        (*env)->ReleaseIntArrayElements(env, jids, ids, JNI_ABORT);
        (*env)->ReleaseIntArrayElements(env, jmasks, masks, JNI_ABORT);
    }
    /* Zero filters = receive nothing (the kernel's meaning of an empty filter list). */
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters, (socklen_t) (n * sizeof *filters)) < 0) {
        int err = errno;
        free(filters);
        throw_errno(env, "setsockopt(CAN_RAW_FILTER)", NULL, err);
        return;
    }
    free(filters);
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_send(JNIEnv *env, jclass cls, jint fd,
        jint id, jbyteArray jdata, jint length) {
    (void) cls;
    struct can_frame frame;
    memset(&frame, 0, sizeof frame);
    if (length < 0 || length > CAN_MAX_DLEN) {
        throw_errno(env, "write (data length outside 0..8)", NULL, EINVAL);
        return;
    }
    frame.can_id = (canid_t) id;
    frame.can_dlc = (__u8) length;
    if (length > 0) {
        (*env)->GetByteArrayRegion(env, jdata, 0, length, (jbyte *) frame.data);
        if ((*env)->ExceptionCheck(env)) {
            return;
        }
    }
    for (;;) {
        ssize_t w = write(fd, &frame, sizeof frame);
        if (w == (ssize_t) sizeof frame) {
            return;
        }
        int err = w < 0 ? errno : EIO;
        if (err == EINTR) {
            continue;
        }
        throw_errno(env, "write", NULL, err);
        return;
    }
}

/*
 * Returns -1 on timeout, else (length << 32) | (id as unsigned 32 bits); the data go to jdata and
 * the kernel's cumulative count of frames dropped on this socket (SO_RXQ_OVFL) to jdropped[0].
 */
JNIEXPORT jlong JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_receive(JNIEnv *env, jclass cls,
        jint fd, jbyteArray jdata, jintArray jdropped, jint timeoutMillis) {
    (void) cls;
    struct pollfd p = { .fd = fd, .events = POLLIN };
    struct timespec start;
    clock_gettime(CLOCK_MONOTONIC, &start);
    int remaining = timeoutMillis;
    for (;;) {
        int r = poll(&p, 1, remaining < 0 ? -1 : remaining);
        if (r == 0) {
            return -1;
        }
        if (r < 0) {
            int err = errno;
            if (err == EINTR) {
                if (timeoutMillis >= 0) {
                    struct timespec now;
                    clock_gettime(CLOCK_MONOTONIC, &now);
                    long spent = (now.tv_sec - start.tv_sec) * 1000L + (now.tv_nsec - start.tv_nsec) / 1000000L;
                    remaining = spent >= timeoutMillis ? 0 : (int) (timeoutMillis - spent);
                }
                continue;
            }
            throw_errno(env, "poll", NULL, err);
            return -1;
        }
        if (p.revents & (POLLERR | POLLNVAL)) {
            int err = EBADF;
            if (p.revents & POLLERR) {
                socklen_t len = sizeof err;
                if (getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) < 0 || err == 0) {
                    err = EIO;
                }
            }
            throw_errno(env, "poll", NULL, err);
            return -1;
        }
        struct can_frame frame;
        struct iovec iov = { .iov_base = &frame, .iov_len = sizeof frame };
        char control[CMSG_SPACE(sizeof(__u32))];
        struct msghdr msg = { .msg_iov = &iov, .msg_iovlen = 1, .msg_control = control,
                .msg_controllen = sizeof control };
        ssize_t n = recvmsg(fd, &msg, 0);
        if (n < 0) {
            int err = errno;
            if (err == EINTR || err == EAGAIN) {
                continue;
            }
            throw_errno(env, "read", NULL, err);
            return -1;
        }
        if (n != (ssize_t) sizeof frame) {
            throw_errno(env, "read (short CAN frame)", NULL, EIO);
            return -1;
        }
        for (struct cmsghdr *c = CMSG_FIRSTHDR(&msg); c != NULL; c = CMSG_NXTHDR(&msg, c)) {
            if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
                __u32 dropped;
                memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
                jint d = (jint) dropped;
                (*env)->SetIntArrayRegion(env, jdropped, 0, 1, &d);
            }
        }
        int len = frame.can_dlc > CAN_MAX_DLEN ? CAN_MAX_DLEN : frame.can_dlc;
        if (len > 0) {
            (*env)->SetByteArrayRegion(env, jdata, 0, len, (const jbyte *) frame.data);
        }
        return ((jlong) len << 32) | (jlong) (frame.can_id & 0xFFFFFFFFu);
    }
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_close(JNIEnv *env, jclass cls, jint fd) {
    (void) cls;
    if (close(fd) < 0) {
        int err = errno;
        if (err != EINTR) {
            throw_errno(env, "close", NULL, err);
        }
    }
}

/* errno's number for a symbolic name such as "ENETDOWN", -1 if unknown: the Java side's table is tested against it. */
JNIEXPORT jlong JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_errnoOf(JNIEnv *env, jclass cls,
        jstring jname) {
    (void) cls;
    const char *name = (*env)->GetStringUTFChars(env, jname, NULL);
    if (name == NULL) {
        return -1;
    }
    jlong result = -1;
    for (int e = 1; e < 4096; e++) {
        const char *n = strerrorname_np(e);
        if (n != NULL && strcmp(n, name) == 0) {
            result = e;
            break;
        }
    }
    (*env)->ReleaseStringUTFChars(env, jname, name);
    return result;
}
