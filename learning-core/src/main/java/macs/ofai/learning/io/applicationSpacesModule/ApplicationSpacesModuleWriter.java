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
}
