package macs.ofai.learning.io.applicationSpace;

import java.io.IOException;

import macs.ofai.learning.data.ApplicationSpace;

/**
 * Stores an ApplicationSpace — its TrajectorySets, Partitioners, ChannelExtractors and
 * EventCharacterisers — on one medium (spec 2.3). Found by {@link ApplicationSpaceWriterFactory}
 * through {@link java.util.ServiceLoader}; implementations need a public no-argument constructor.
 */
public interface ApplicationSpaceWriter {

    /** The medium written to, one of the {@link macs.ofai.learning.io.MediaType} strings. */
    String getMediaType();

    /**
     * Stores {@code space} at {@code location} so that afterwards exactly it is stored there (sets
     * and derived objects no longer in the space are removed). A failure leaves what was stored
     * before intact.
     *
     * @param location for {@code filesystem}: the space's folder
     * @throws IOException a {@link macs.ofai.learning.io.StorageException} naming what could not be
     *                     stored
     */
    void write(ApplicationSpace space, String location) throws IOException;
}
