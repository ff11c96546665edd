package macs.ofai.learning.io.applicationSpacesModule;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.io.StorageException;

/**
 * Reads an ApplicationSpacesModule from one medium (spec 3.3.1). Found by
 * {@link ApplicationSpacesModuleReaderFactory} through {@link java.util.ServiceLoader}
 * ({@code META-INF/services/macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReader});
 * implementations need a public no-argument constructor and must be thread-safe.
 */
public interface ApplicationSpacesModuleReader {

    /** The medium read from, one of the {@link macs.ofai.learning.io.MediaType} strings. */
    String getMediaType();

    /**
     * Reads the whole module stored at {@code location}.
     *
     * @param location for {@code filesystem}: the module folder; its name is the module's ID
     * @throws StorageException naming folder, file and line of what is missing or malformed
     */
    ApplicationSpacesModule read(String location) throws StorageException;

    /**
     * Reads one ApplicationSpace of the module stored at {@code location}.
     *
     * @throws StorageException where the module or the space is missing, or anything is malformed
     */
    ApplicationSpace readApplicationSpace(String spaceID, String location) throws StorageException;
}
