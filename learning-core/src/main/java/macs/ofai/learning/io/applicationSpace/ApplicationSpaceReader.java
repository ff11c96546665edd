package macs.ofai.learning.io.applicationSpace;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.io.StorageException;

/**
 * Reads an ApplicationSpace from one medium (spec 2.3): first its TrajectorySets, then its derived
 * objects with the space as context. Found by {@link ApplicationSpaceReaderFactory} through
 * {@link java.util.ServiceLoader}; implementations need a public no-argument constructor.
 */
public interface ApplicationSpaceReader {

    /** The medium read from, one of the {@link macs.ofai.learning.io.MediaType} strings. */
    String getMediaType();

    /**
     * Reads the ApplicationSpace stored at {@code location}.
     *
     * @param location for {@code filesystem}: the space's folder, whose (decoded) name is the ID
     * @throws StorageException naming the folder, file and line of what is missing or malformed
     */
    ApplicationSpace read(String location) throws StorageException;
}
