package macs.ofai.learning.io.partitioner;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;

import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.learning.io.StorageException;

/**
 * Finds the {@link PartitionerWriter} of a Partitioner class among those registered with
 * {@link java.util.ServiceLoader} (spec 2.3), and writes a Partitioner's whole document with it.
 */
public final class PartitionerWriterFactory {
    private PartitionerWriterFactory() {
    }

    /**
     * The writer registered for the class of {@code object} on {@code mediaType}
     * ({@link macs.ofai.learning.io.MediaType}).
     *
     * @throws StorageException naming the class where none is registered
     */
    public static PartitionerWriter getWriter(Partitioner object, String mediaType) throws StorageException {
        return PartitionerStorage.FORMAT.writerFor(object.getClass(), mediaType);
    }

    /**
     * Writes the document of {@code object} ({@code <Partitioner class="…">} and the writer's content)
     * to {@code out}, which is not closed; {@code fileName} is used in errors.
     *
     * @throws IOException if no writer is registered for its class or writing fails
     */
    public static void write(Partitioner object, OutputStream out, String fileName) throws IOException {
        PartitionerStorage.FORMAT.write(object, out, fileName);
    }

    /**
     * Replaces {@code file} atomically by the document of {@code object}: on failure the old
     * file is untouched.
     *
     * @throws IOException if no writer is registered for its class or writing fails
     */
    public static void write(Partitioner object, Path file) throws IOException {
        PartitionerStorage.FORMAT.write(object, file);
    }
}
