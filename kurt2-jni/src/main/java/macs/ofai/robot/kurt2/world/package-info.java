/**
 * The simulated Kurt2's world (spec 2.1, DESIGN 11): a 2D world file of walls, obstacles and boxes,
 * the base's footprint and sensor placement, and its physics in the world (contact, stall, pushing),
 * from which {@link macs.ofai.robot.kurt2.Kurt2Simulator} makes the board's CAN frames.
 */
package macs.ofai.robot.kurt2.world;
