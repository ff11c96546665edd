/**
 * The Kurt2 robot base over CAN (spec 2.1, DESIGN.md section 11): raw CAN frames and buses (a
 * SocketCAN backend through the C JNI shim in {@code src/main/c}, and an in-process backend for
 * tests and the simulator), the Kurt2 protocol of the University of Osnabrück's base
 * ({@link macs.ofai.robot.kurt2.Kurt2Protocol}), the driver {@link macs.ofai.robot.kurt2.Kurt2}
 * that keeps the base safe and records its sensors as GenericTrajectories, and a board simulator
 * {@link macs.ofai.robot.kurt2.Kurt2Simulator}.
 */
package macs.ofai.robot.kurt2;
