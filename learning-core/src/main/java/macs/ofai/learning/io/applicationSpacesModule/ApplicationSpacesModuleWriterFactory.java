package macs.ofai.learning.io.applicationSpacesModule;

import java.util.List;

import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.StorageProviders;

/**
 * Finds an {@link ApplicationSpacesModuleWriter} (spec 3.3.1) among the implementations registered
 * with {@link java.util.ServiceLoader}, by medium ({@code MediatypeWriter}) and package
 * ({@code ApplicationSpacesModuleWriterPackage}): {@link MediaType#DEFAULT_PACKAGE} means the
 * built-ins of this package ({@link ApplicationSpacesModuleFileWriter} for {@code filesystem}); any
 * other package name admits only implementations whose class is in exactly that package.
 */
public final class ApplicationSpacesModuleWriterFactory {
    private ApplicationSpacesModuleWriterFactory() {
    }

    /**
     * The built-in writer for {@code mediaType}.
     *
     * @throws StorageException naming the medium where there is none
     */
    public static ApplicationSpacesModuleWriter getWriter(String mediaType) throws StorageException {
        return getWriter(mediaType, MediaType.DEFAULT_PACKAGE);
    }

    /**
     * The writer for {@code mediaType} whose class is in {@code packageName}
     * ({@link MediaType#DEFAULT_PACKAGE} or blank for the built-ins).
     *
     * @throws StorageException naming the parameters' values where there is none
     */
    public static ApplicationSpacesModuleWriter getWriter(String mediaType, String packageName) throws StorageException {
        List<ApplicationSpacesModuleWriter> found = StorageProviders.select(ApplicationSpacesModuleWriter.class,
                mediaType, packageName, ApplicationSpacesModuleWriterFactory.class.getPackageName(),
                ApplicationSpacesModuleWriter::getMediaType);
        if (found.isEmpty()) {
            throw new StorageException((String) null, -1, "no ApplicationSpacesModuleWriter for MediatypeWriter '"
                    + MediaType.normalize(mediaType) + "' in ApplicationSpacesModuleWriterPackage '" + packageName + "'");
        }
        return found.get(0);
    }
}
