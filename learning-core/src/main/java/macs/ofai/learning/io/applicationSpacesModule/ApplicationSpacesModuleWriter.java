package macs.ofai.learning.io.applicationSpacesModule;

import java.io.IOException;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;

/**
 * Stores an ApplicationSpacesModule on one medium (spec 3.3.1): the whole module, one
 * ApplicationSpace, or — incrementally, as data arrives — one TrajectorySet. Found by
 * {@link ApplicationSpacesModuleWriterFactory} through {@link java.util.ServiceLoader}
 * ({@code META-INF/services/macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriter});
 * implementations need a public no-argument constructor and must be thread-safe.
 *
 * <p>Every method either succeeds or leaves what was stored before intact.
 */
public interface ApplicationSpacesModuleWriter {

    /** The medium written to, one of the {@link macs.ofai.learning.io.MediaType} strings. */
    String getMediaType();

    /**
     * Stores {@code module} at {@code location} so that exactly it is stored there afterwards
     * (spaces, sets and derived objects no longer present are removed).
     *
     * @param location for {@code filesystem}: the module folder (created where missing)
     * @throws IOException a {@link macs.ofai.learning.io.StorageException} naming what could not
     *                     be stored; the stored module is then unchanged
     */
    void write(ApplicationSpacesModule module, String location) throws IOException;

    /**
     * Stores one ApplicationSpace into the module at {@code location}, mirroring it (its sets and
     * derived objects no longer present are removed); other spaces are not touched.
     *
     * @throws IOException as {@link #write(ApplicationSpacesModule, String)}
     */
    void writeApplicationSpace(ApplicationSpace space, String location) throws IOException;

    /**
     * Stores one TrajectorySet into ApplicationSpace {@code spaceID} of the module at
     * {@code location} (module and space created where missing), replacing a stored set of the
     * same ID; durable when this returns. Other sets are not touched.
     *
     * @throws IOException a {@link macs.ofai.learning.io.StorageException} naming what could not
     *                     be stored; then nothing was changed
     */
    void writeTrajectorySet(String spaceID, TrajectorySet set, String location) throws IOException;

    /**
     * Removes the stored TrajectorySet {@code setID} of ApplicationSpace {@code spaceID}; durable
     * when this returns.
     *
     * @return whether it was stored
     * @throws IOException where it cannot be removed
     */
    boolean removeTrajectorySet(String spaceID, String setID, String location) throws IOException;

    /**
     * Whether {@code location} already holds stored data, which a whole {@link #write} there
     * would replace; callers that must not replace what the user did not name for replacement ask
     * first. A writer that cannot tell says true, so that nothing is replaced unasked.
     *
     * @throws IOException where the location cannot be examined
     */
    default boolean holdsData(String location) throws IOException {
        return true;
    }

    /**
     * Moves what is stored at {@code location} aside to a dated backup (nothing is deleted) and
     * returns the backup's location; afterwards {@code location} is free.
     *
     * @throws IOException where it cannot be moved; a writer that cannot keep backups says so
     */
    default String keepAsBackup(String location) throws IOException {
        throw new IOException(getClass().getName() + " (media type " + getMediaType()
                + ") cannot keep a backup of " + location);
    }
}
