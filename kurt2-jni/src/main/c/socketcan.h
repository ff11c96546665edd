/*
 * The SocketCAN C API of the Kurt2 shim: plain C over raw CAN sockets, no JNI.
 *
 * Every function returns a non-negative result on success and -errno on failure; where the
 * failing step is not evident from the function, *operation is set to a static string naming it
 * (e.g. "ioctl(SIOCGIFINDEX)"), so a caller can say what failed without a second error channel.
 * Frame identifiers are in the kernel's encoding (CAN_EFF_FLAG, CAN_RTR_FLAG, CAN_ERR_FLAG in the
 * top bits). socketcan_jni.c turns a negative return into a Java exception at the boundary and
 * nowhere else (the layering of WPILib's HAL: one C API, one status check in the glue).
 */
#ifndef KURT2_SOCKETCAN_H
#define KURT2_SOCKETCAN_H

#include <linux/can.h>
#include <stddef.h>
#include <stdint.h>

/*
 * Opens a raw CAN socket bound to ifname. A positive receive_buffer is set (SO_RCVBUFFORCE where
 * permitted, else SO_RCVBUF) before the bind, so no frame meets the default queue; the kernel's
 * count of dropped frames is asked for (SO_RXQ_OVFL). A down interface is refused with -ENETDOWN
 * (it would accept the bind and fail every send). Returns the descriptor, or -errno with
 * *operation naming the failed step; nothing stays open on failure.
 */
int k2can_open(const char *ifname, int receive_buffer, const char **operation);

/* Asks for a receive queue of bytes (SO_RCVBUFFORCE, else SO_RCVBUF); the size granted, or -errno. */
int k2can_set_receive_buffer(int fd, int bytes, const char **operation);

/* Sets an int option of SOL_CAN_RAW (CAN_RAW_LOOPBACK, CAN_RAW_RECV_OWN_MSGS); 0 or -errno. */
int k2can_set_raw_option(int fd, int option, int value);

/* The error classes (CAN_ERR_* bits) that arrive as error frames; 0 or -errno. */
int k2can_set_error_filter(int fd, uint32_t mask);

/* Replaces the receive filters; n == 0 receives no data frame at all. 0 or -errno. */
int k2can_set_filters(int fd, const struct can_filter *filters, size_t n);

/* Writes one frame (retried on EINTR); 0, or -errno (-EIO for a short write). */
int k2can_send(int fd, const struct can_frame *frame);

/*
 * Waits up to timeout_ms (negative: forever) for a frame. Returns 1 with the frame (its length
 * clamped to 8) and, where the kernel sent it, its cumulative drop count in *dropped; 0 on timeout;
 * or -errno with *operation naming "poll" or "read" (-EIO for a short frame).
 */
int k2can_receive(int fd, struct can_frame *frame, uint32_t *dropped, int timeout_ms, const char **operation);

/* Closes the socket; 0 or -errno (EINTR counts as closed, as on Linux the descriptor is gone). */
int k2can_close(int fd);

/* errno's number for a symbolic name such as "ENETDOWN", -1 if unknown. */
int k2can_errno_of(const char *name);

#endif
