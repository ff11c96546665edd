/*
 * JNI glue of macs.ofai.robot.kurt2.SocketCanNative over the C API of socketcan.h.
 *
 * Thin on purpose: each entry point copies its arguments out of Java, calls one C function and
 * passes the result through check(), which turns a negative return (-errno) into a
 * macs.ofai.robot.kurt2.CanException carrying the operation, the interface, errno, errno's
 * symbolic name and strerror's text. Nothing else here makes a system call or reads errno.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <jni.h>
#include <linux/can/raw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "macs_ofai_robot_kurt2_SocketCanNative.h"
#include "socketcan.h"

#define EXCEPTION_CLASS "macs/ofai/robot/kurt2/CanException"

/* Throws CanException(operation, interface, err, errnoName, text). */
static void throw_can_exception(JNIEnv *env, const char *operation, const char *ifname, int err) {
    jclass cls = (*env)->FindClass(env, EXCEPTION_CLASS);
    if (cls == NULL) {
        return; /* NoClassDefFoundError is pending */
    }
    jmethodID ctor = (*env)->GetMethodID(env, cls, "<init>",
            "(Ljava/lang/String;Ljava/lang/String;ILjava/lang/String;Ljava/lang/String;)V");
    if (ctor == NULL) {
        return;
    }
    const char *name = strerrorname_np(err);
    char text[256];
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

/* The one status check: a negative rc throws and returns 0 (the caller returns at once); else 1. */
static int check(JNIEnv *env, int rc, const char *operation, const char *ifname) {
    if (rc >= 0) {
        return 1;
    }
    throw_can_exception(env, operation, ifname, -rc);
    return 0;
}

JNIEXPORT jint JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_open(JNIEnv *env, jclass cls,
        jstring jifname, jint receiveBuffer) {
    (void) cls;
    const char *ifname = (*env)->GetStringUTFChars(env, jifname, NULL);
    if (ifname == NULL) {
        return -1;
    }
    const char *operation = "open";
    int fd = k2can_open(ifname, receiveBuffer, &operation);
    check(env, fd, operation, ifname);
    (*env)->ReleaseStringUTFChars(env, jifname, ifname);
    return fd;
}

JNIEXPORT jint JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setReceiveBufferSize(JNIEnv *env, jclass cls,
        jint fd, jint bytes) {
    (void) cls;
    const char *operation = "setsockopt(SO_RCVBUF)";
    int granted = k2can_set_receive_buffer(fd, bytes, &operation);
    return check(env, granted, operation, NULL) ? granted : -1;
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setLoopback(JNIEnv *env, jclass cls,
        jint fd, jboolean on) {
    (void) cls;
    check(env, k2can_set_raw_option(fd, CAN_RAW_LOOPBACK, on ? 1 : 0), "setsockopt(CAN_RAW_LOOPBACK)", NULL);
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setReceiveOwnMessages(JNIEnv *env,
        jclass cls, jint fd, jboolean on) {
    (void) cls;
    check(env, k2can_set_raw_option(fd, CAN_RAW_RECV_OWN_MSGS, on ? 1 : 0), "setsockopt(CAN_RAW_RECV_OWN_MSGS)",
            NULL);
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setErrorFilter(JNIEnv *env, jclass cls,
        jint fd, jint mask) {
    (void) cls;
    check(env, k2can_set_error_filter(fd, (uint32_t) mask), "setsockopt(CAN_RAW_ERR_FILTER)", NULL);
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_setFilters(JNIEnv *env, jclass cls,
        jint fd, jintArray jids, jintArray jmasks) {
    (void) cls;
    jsize n = (*env)->GetArrayLength(env, jids);
    if ((*env)->GetArrayLength(env, jmasks) != n) {
        check(env, -EINVAL, "setsockopt(CAN_RAW_FILTER): ids and masks differ in length", NULL);
        return;
    }
    struct can_filter *filters = NULL;
    jint *ids = NULL;
    jint *masks = NULL;
    if (n > 0) {
        filters = calloc((size_t) n, sizeof *filters);
        ids = calloc((size_t) n, sizeof *ids);
        masks = calloc((size_t) n, sizeof *masks);
    }
    int rc = n > 0 && (filters == NULL || ids == NULL || masks == NULL) ? -ENOMEM : 0;
    if (rc == 0 && n > 0) {
        (*env)->GetIntArrayRegion(env, jids, 0, n, ids);
        (*env)->GetIntArrayRegion(env, jmasks, 0, n, masks);
        for (jsize i = 0; i < n; i++) {
            filters[i].can_id = (canid_t) ids[i];
            filters[i].can_mask = (canid_t) masks[i];
        }
    }
    if (rc == 0) {
        rc = k2can_set_filters(fd, filters, (size_t) n);
    }
    free(filters);
    free(ids);
    free(masks);
    check(env, rc, "setsockopt(CAN_RAW_FILTER)", NULL);
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_send(JNIEnv *env, jclass cls, jint fd,
        jint id, jbyteArray jdata, jint length) {
    (void) cls;
    if (length < 0 || length > CAN_MAX_DLEN) {
        check(env, -EINVAL, "write (data length outside 0..8)", NULL);
        return;
    }
    struct can_frame frame;
    memset(&frame, 0, sizeof frame);
    frame.can_id = (canid_t) id;
    frame.can_dlc = (__u8) length;
    if (length > 0) {
        (*env)->GetByteArrayRegion(env, jdata, 0, length, (jbyte *) frame.data);
        if ((*env)->ExceptionCheck(env)) {
            return;
        }
    }
    check(env, k2can_send(fd, &frame), "write", NULL);
}

/*
 * Returns -1 on timeout, else (length << 32) | (id as unsigned 32 bits); the data go to jdata and
 * the kernel's cumulative count of frames dropped on this socket (SO_RXQ_OVFL) to jdropped[0].
 */
JNIEXPORT jlong JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_receive(JNIEnv *env, jclass cls,
        jint fd, jbyteArray jdata, jintArray jdropped, jint timeoutMillis) {
    (void) cls;
    jint previous;
    (*env)->GetIntArrayRegion(env, jdropped, 0, 1, &previous);
    uint32_t dropped = (uint32_t) previous;
    struct can_frame frame;
    const char *operation = "read";
    int rc = k2can_receive(fd, &frame, &dropped, timeoutMillis, &operation);
    if (!check(env, rc, operation, NULL) || rc == 0) {
        return -1;
    }
    jint d = (jint) dropped;
    (*env)->SetIntArrayRegion(env, jdropped, 0, 1, &d);
    if (frame.can_dlc > 0) {
        (*env)->SetByteArrayRegion(env, jdata, 0, frame.can_dlc, (const jbyte *) frame.data);
    }
    return ((jlong) frame.can_dlc << 32) | (jlong) (frame.can_id & 0xFFFFFFFFu);
}

JNIEXPORT void JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_close(JNIEnv *env, jclass cls, jint fd) {
    (void) cls;
    check(env, k2can_close(fd), "close", NULL);
}

/* errno's number for a symbolic name such as "ENETDOWN", -1 if unknown: the Java side's table is tested against it. */
JNIEXPORT jlong JNICALL Java_macs_ofai_robot_kurt2_SocketCanNative_errnoOf(JNIEnv *env, jclass cls,
        jstring jname) {
    (void) cls;
    const char *name = (*env)->GetStringUTFChars(env, jname, NULL);
    if (name == NULL) {
        return -1;
    }
    jlong result = k2can_errno_of(name);
    (*env)->ReleaseStringUTFChars(env, jname, name);
    return result;
}
