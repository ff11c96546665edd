package macs.ofai.learning.io.channelExtractor;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.io.StorageException;

/**
 * Finds the {@link ChannelExtractorWriter} of a ChannelExtractor class among those registered with
 * {@link java.util.ServiceLoader} (spec 2.3), and writes a ChannelExtractor's whole document with it.
 */
public final class ChannelExtractorWriterFactory {
    private ChannelExtractorWriterFactory() {
    }

    /**
     * The writer registered for the class of {@code object} on {@code mediaType}
     * ({@link macs.ofai.learning.io.MediaType}).
     *
     * @throws StorageException naming the class where none is registered
     */
    public static ChannelExtractorWriter getWriter(ChannelExtractor object, String mediaType) throws StorageException {
        return ChannelExtractorStorage.FORMAT.writerFor(object.getClass(), mediaType);
    }

    /**
     * Writes the document of {@code object} ({@code <ChannelExtractor class="…">} and the writer's content)
     * to {@code out}, which is not closed; {@code fileName} is used in errors.
     *
     * @throws IOException if no writer is registered for its class or writing fails
     */
    public static void write(ChannelExtractor object, OutputStream out, String fileName) throws IOException {
        ChannelExtractorStorage.FORMAT.write(object, out, fileName);
    }

    /**
     * Replaces {@code file} atomically by the document of {@code object}: on failure the old
     * file is untouched.
     *
     * @throws IOException if no writer is registered for its class or writing fails
     */
    public static void write(ChannelExtractor object, Path file) throws IOException {
        ChannelExtractorStorage.FORMAT.write(object, file);
    }
}
