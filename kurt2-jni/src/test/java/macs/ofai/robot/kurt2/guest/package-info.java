/**
 * Tests that need the kernel's SocketCAN and vcan0: they run inside the qemu guest that
 * {@code GuestSocketCanIT} boots (DESIGN.md section 11), never on the host.
 */
package macs.ofai.robot.kurt2.guest;
