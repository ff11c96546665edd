/**
 * Storing and reading GenericTrajectories (spec 2.2.2, 2.3, annex A.1): the interfaces
 * {@link macs.ofai.learning.io.trajectory.TrajectoryWriter} and
 * {@link macs.ofai.learning.io.trajectory.TrajectoryReader}, their factories (found by
 * {@link java.util.ServiceLoader}, keyed by media type; the package {@code DEFAULT} is this one),
 * and the file-system implementations that write and read {@code trajectory.xml} following
 * {@code dtd/GenericTrajectory.dtd}: {@code Type} the canonical name of a type registered in
 * {@link macs.ofai.learning.data.types.DataTypeRegistry}, {@code Time} long milliseconds,
 * {@code Data} the value's {@code toString()}, begin and end the effective begin and end of the
 * application.
 */
package macs.ofai.learning.io.trajectory;
