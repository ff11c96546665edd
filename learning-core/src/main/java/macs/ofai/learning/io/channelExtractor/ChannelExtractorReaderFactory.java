package macs.ofai.learning.io.channelExtractor;

import java.nio.file.Path;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * Finds the {@link ChannelExtractorReader} for a stored ChannelExtractor by the class name its root element carries,
 * among the readers registered with {@link java.util.ServiceLoader} (spec 2.3), and reads the
 * document with it. A class name no reader declares is refused; nothing is loaded by name.
 */
public final class ChannelExtractorReaderFactory {
    private ChannelExtractorReaderFactory() {
    }

    /**
     * The reader registered for the class named {@code className} on {@code mediaType}.
     *
     * @throws StorageException naming the class where none is registered
     */
    public static ChannelExtractorReader getReader(String className, String mediaType) throws StorageException {
        return ChannelExtractorStorage.FORMAT.readerFor(className, mediaType, null, -1);
    }

    /**
     * Reads a ChannelExtractor from {@code in} (not yet entered), with {@code space} as context.
     *
     * @throws StorageException for malformed XML, a wrong root element, an unregistered class, or
     *                          a fault the reader finds; file and line named
     */
    public static ChannelExtractor read(XmlInput in, ApplicationSpace space) throws StorageException {
        return ChannelExtractorStorage.FORMAT.read(in, space);
    }

    /**
     * Reads the ChannelExtractor stored in {@code file}, with {@code space} as context.
     *
     * @throws StorageException as {@link #read(XmlInput, ApplicationSpace)}, or where the file is missing
     */
    public static ChannelExtractor read(Path file, ApplicationSpace space) throws StorageException {
        return ChannelExtractorStorage.FORMAT.read(file, space);
    }
}
