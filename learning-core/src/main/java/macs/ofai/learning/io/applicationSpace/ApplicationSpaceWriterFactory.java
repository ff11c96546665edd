package macs.ofai.learning.io.applicationSpace;

import java.util.List;

import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.StorageProviders;

/**
 * Finds an {@link ApplicationSpaceWriter} for a medium among the implementations registered with
 * {@link java.util.ServiceLoader} (spec 2.3). The package {@link MediaType#DEFAULT_PACKAGE} means
 * the built-ins (this package: {@link ApplicationSpaceFileWriter} for {@code filesystem}); any other
 * package name admits only implementations whose class is in exactly that package.
 */
public final class ApplicationSpaceWriterFactory {
    private ApplicationSpaceWriterFactory() {
    }

    /**
     * The built-in writer for {@code mediaType}.
     *
     * @throws StorageException naming the medium where there is none
     */
    public static ApplicationSpaceWriter getWriter(String mediaType) throws StorageException {
        return getWriter(mediaType, MediaType.DEFAULT_PACKAGE);
    }

    /**
     * The writer for {@code mediaType} whose class is in {@code packageName}.
     *
     * @throws StorageException naming medium and package where there is none
     */
    public static ApplicationSpaceWriter getWriter(String mediaType, String packageName) throws StorageException {
        List<ApplicationSpaceWriter> found = StorageProviders.select(ApplicationSpaceWriter.class, mediaType,
                packageName, ApplicationSpaceWriterFactory.class.getPackageName(), ApplicationSpaceWriter::getMediaType);
        if (found.isEmpty()) {
            throw new StorageException((String) null, -1, "no ApplicationSpaceWriter for medium '"
                    + MediaType.normalize(mediaType) + "' in package '" + packageName + "'");
        }
        return found.get(0);
    }
}
