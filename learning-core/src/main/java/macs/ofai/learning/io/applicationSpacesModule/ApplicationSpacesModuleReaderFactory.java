package macs.ofai.learning.io.applicationSpacesModule;

import java.util.List;

import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.StorageProviders;

/**
 * Finds an {@link ApplicationSpacesModuleReader} (spec 3.3.1) among the implementations registered
 * with {@link java.util.ServiceLoader}, by medium ({@code MediatypeReader}) and package
 * ({@code ApplicationSpacesModuleReaderPackage}): {@link MediaType#DEFAULT_PACKAGE} means the
 * built-ins of this package ({@link ApplicationSpacesModuleFileReader} for {@code filesystem}); any
 * other package name admits only implementations whose class is in exactly that package.
 */
public final class ApplicationSpacesModuleReaderFactory {
    private ApplicationSpacesModuleReaderFactory() {
    }

    /**
     * The built-in reader for {@code mediaType}.
     *
     * @throws StorageException naming the medium where there is none
     */
    public static ApplicationSpacesModuleReader getReader(String mediaType) throws StorageException {
        return getReader(mediaType, MediaType.DEFAULT_PACKAGE);
    }

    /**
     * The reader for {@code mediaType} whose class is in {@code packageName}
     * ({@link MediaType#DEFAULT_PACKAGE} or blank for the built-ins).
     *
     * @throws StorageException naming the parameters' values where there is none
     */
    public static ApplicationSpacesModuleReader getReader(String mediaType, String packageName) throws StorageException {
        List<ApplicationSpacesModuleReader> found = StorageProviders.select(ApplicationSpacesModuleReader.class,
                mediaType, packageName, ApplicationSpacesModuleReaderFactory.class.getPackageName(),
                ApplicationSpacesModuleReader::getMediaType);
        if (found.isEmpty()) {
            throw new StorageException((String) null, -1, "no ApplicationSpacesModuleReader for MediatypeReader '"
                    + MediaType.normalize(mediaType) + "' in ApplicationSpacesModuleReaderPackage '" + packageName + "'");
        }
        return found.get(0);
    }
}
