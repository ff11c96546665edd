/**
 * The data structures of the learning architecture (spec 2.2): time-stamped
 * {@link macs.ofai.learning.data.GenericTrajectory}s, the {@link macs.ofai.learning.data.TrajectorySet}s
 * of one behaviour application, the behaviour-related {@link macs.ofai.learning.data.ApplicationSpace}s
 * and the {@link macs.ofai.learning.data.ApplicationSpacesModule} holding them, and the
 * {@link macs.ofai.learning.data.Part} of a trajectory an algorithm works on.
 */
package macs.ofai.learning.data;
