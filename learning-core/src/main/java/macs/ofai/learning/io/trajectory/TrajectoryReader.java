package macs.ofai.learning.io.trajectory;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.io.StorageException;

/**
 * Reads GenericTrajectories from one medium (spec 2.3). Implementations are found by
 * {@link TrajectoryReaderFactory} through {@link java.util.ServiceLoader}: list them in
 * {@code META-INF/services/macs.ofai.learning.io.trajectory.TrajectoryReader}; they need a public
 * no-argument constructor and must be thread-safe.
 */
public interface TrajectoryReader {

    /** The medium read from, one of the {@link macs.ofai.learning.io.MediaType} strings. */
    String getMediaType();

    /**
     * Reads the trajectory stored at {@code location}.
     *
     * @param location where, in the medium's terms; for {@code filesystem} the trajectory's folder
     *                 (holding {@code trajectory.xml})
     * @throws StorageException naming file and line for missing or malformed data
     */
    GenericTrajectory<?> read(String location) throws StorageException;
}
