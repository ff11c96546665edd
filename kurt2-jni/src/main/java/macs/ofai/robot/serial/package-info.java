/**
 * The robot's serial devices (spec 2.1: "the servos of the pan-tilt-cameras and the laser scanner as
 * well as the used robotic arm", reached through USB-COM adapters), over jSerialComm: the SICK
 * LMS 200 laser scanner ({@link macs.ofai.robot.serial.SickLms200}), a pan-tilt unit on a Pololu
 * Maestro ({@link macs.ofai.robot.serial.PanTiltUnit}, {@link macs.ofai.robot.serial.MaestroServoController})
 * and an arm on a Lynxmotion SSC-32 ({@link macs.ofai.robot.serial.Ssc32Arm}), each with a device
 * simulator that speaks the protocol from the other end of a port (DESIGN.md section 11).
 */
package macs.ofai.robot.serial;
