package macs.ofai.learning.io.trajectory;

import java.io.IOException;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * Stores GenericTrajectories on one medium (spec 2.3). Implementations are found by
 * {@link TrajectoryWriterFactory} through {@link java.util.ServiceLoader}: list them in
 * {@code META-INF/services/macs.ofai.learning.io.trajectory.TrajectoryWriter}; they need a public
 * no-argument constructor and must be thread-safe.
 */
public interface TrajectoryWriter {

    /** The medium written to, one of the {@link macs.ofai.learning.io.MediaType} strings. */
    String getMediaType();

    /**
     * Stores {@code trajectory} at {@code location}, replacing what was stored there; on failure
     * what was stored before is untouched.
     *
     * @param location where, in the medium's terms; for {@code filesystem} the trajectory's folder
     *                 (created where missing), which then holds {@code trajectory.xml}
     * @throws IOException a {@link macs.ofai.learning.io.StorageException} naming the location
     *                     where the trajectory cannot be stored (unregistered type, a datum whose
     *                     string form does not read back, I/O failure)
     */
    void write(GenericTrajectory<?> trajectory, String location) throws IOException;
}
