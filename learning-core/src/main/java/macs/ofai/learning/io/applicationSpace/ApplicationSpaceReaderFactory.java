package macs.ofai.learning.io.applicationSpace;

import java.util.List;

import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.StorageProviders;

/**
 * Finds an {@link ApplicationSpaceReader} for a medium among the implementations registered with
 * {@link java.util.ServiceLoader} (spec 2.3). The package {@link MediaType#DEFAULT_PACKAGE} means
 * the built-ins (this package: {@link ApplicationSpaceFileReader} for {@code filesystem}); any other
 * package name admits only implementations whose class is in exactly that package.
 */
public final class ApplicationSpaceReaderFactory {
    private ApplicationSpaceReaderFactory() {
    }

    /**
     * The built-in reader for {@code mediaType}.
     *
     * @throws StorageException naming the medium where there is none
     */
    public static ApplicationSpaceReader getReader(String mediaType) throws StorageException {
        return getReader(mediaType, MediaType.DEFAULT_PACKAGE);
    }

    /**
     * The reader for {@code mediaType} whose class is in {@code packageName}.
     *
     * @throws StorageException naming medium and package where there is none
     */
    public static ApplicationSpaceReader getReader(String mediaType, String packageName) throws StorageException {
        List<ApplicationSpaceReader> found = StorageProviders.select(ApplicationSpaceReader.class, mediaType,
                packageName, ApplicationSpaceReaderFactory.class.getPackageName(), ApplicationSpaceReader::getMediaType);
        if (found.isEmpty()) {
            throw new StorageException((String) null, -1, "no ApplicationSpaceReader for medium '"
                    + MediaType.normalize(mediaType) + "' in package '" + packageName + "'");
        }
        return found.get(0);
    }
}
