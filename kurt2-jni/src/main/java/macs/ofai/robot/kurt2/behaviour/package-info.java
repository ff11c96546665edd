/**
 * The base's behaviours (drive-forward, turn, back-off), the runner that applies them with the
 * behaviour state and the bumper safety stop, and an exploration policy that applies them from
 * varied poses: the robot side of spec 2.1's behaviour applications, whose recordings the learning
 * architecture turns into affordances.
 */
package macs.ofai.robot.kurt2.behaviour;
