/** Test support of kurt2-jni: the optional tools its tests need and how a missing one is reported. */
package macs.ofai.robot.testing;
