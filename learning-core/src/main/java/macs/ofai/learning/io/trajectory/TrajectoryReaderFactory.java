package macs.ofai.learning.io.trajectory;

import java.util.List;

import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.StorageProviders;

/**
 * Finds a {@link TrajectoryReader} for a medium among the implementations registered with
 * {@link java.util.ServiceLoader} (spec 2.2.2, 2.3). The package {@link MediaType#DEFAULT_PACKAGE}
 * means the built-ins (this package: {@link GenericTrajectoryXMLFileReader} for {@code filesystem});
 * any other package name admits only implementations whose class is in exactly that package.
 */
public final class TrajectoryReaderFactory {
    private TrajectoryReaderFactory() {
    }

    /**
     * The built-in reader for {@code mediaType}.
     *
     * @throws StorageException naming the medium where there is none
     */
    public static TrajectoryReader getReader(String mediaType) throws StorageException {
        return getReader(mediaType, MediaType.DEFAULT_PACKAGE);
    }

    /**
     * The reader for {@code mediaType} whose class is in {@code packageName}
     * ({@link MediaType#DEFAULT_PACKAGE} for the built-ins).
     *
     * @throws StorageException naming medium and package where there is none
     */
    public static TrajectoryReader getReader(String mediaType, String packageName) throws StorageException {
        List<TrajectoryReader> found = StorageProviders.select(TrajectoryReader.class, mediaType, packageName,
                TrajectoryReaderFactory.class.getPackageName(), TrajectoryReader::getMediaType);
        if (found.isEmpty()) {
            throw new StorageException((String) null, -1, "no TrajectoryReader for medium '"
                    + MediaType.normalize(mediaType) + "' in package '" + packageName + "'");
        }
        return found.get(0);
    }
}
