package macs.ofai.learning.io;

import java.util.Locale;

/**
 * The names of the storage media readers and writers are registered for (spec 3.3.1's
 * {@code MediatypeReader} / {@code MediatypeWriter}). {@link #FILESYSTEM} is the default and the
 * only built-in medium; a provider for another medium (a data base, say) declares its own string.
 */
public final class MediaType {
    /** Files and folders on a local file system: the built-in medium. */
    public static final String FILESYSTEM = "filesystem";

    /** The medium used where none is given. */
    public static final String DEFAULT = FILESYSTEM;

    /**
     * The value of a {@code ...ReaderPackage} / {@code ...WriterPackage} parameter that selects the
     * built-in providers.
     */
    public static final String DEFAULT_PACKAGE = "DEFAULT";

    private MediaType() {
    }

    /**
     * The canonical form of a media type parameter: stripped and lower case; {@link #DEFAULT} for
     * null or blank.
     */
    public static String normalize(String mediaType) {
        if (mediaType == null || mediaType.isBlank()) {
            return DEFAULT;
        }
        return mediaType.strip().toLowerCase(Locale.ROOT);
    }
}
