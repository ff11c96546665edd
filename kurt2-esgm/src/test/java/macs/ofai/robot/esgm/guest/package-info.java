/** Tests that run only inside the qemu guest of kurt2-jni (vcan0), started by GuestLearningIT. */
package macs.ofai.robot.esgm.guest;
