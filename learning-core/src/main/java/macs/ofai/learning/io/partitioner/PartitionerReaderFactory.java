package macs.ofai.learning.io.partitioner;

import java.nio.file.Path;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * Finds the {@link PartitionerReader} for a stored Partitioner by the class name its root element carries,
 * among the readers registered with {@link java.util.ServiceLoader} (spec 2.3), and reads the
 * document with it. A class name no reader declares is refused; nothing is loaded by name.
 */
public final class PartitionerReaderFactory {
    private PartitionerReaderFactory() {
    }

    /**
     * The reader registered for the class named {@code className} on {@code mediaType}.
     *
     * @throws StorageException naming the class where none is registered
     */
    public static PartitionerReader getReader(String className, String mediaType) throws StorageException {
        return PartitionerStorage.FORMAT.readerFor(className, mediaType, null, -1);
    }

    /**
     * Reads a Partitioner from {@code in} (not yet entered), with {@code space} as context.
     *
     * @throws StorageException for malformed XML, a wrong root element, an unregistered class, or
     *                          a fault the reader finds; file and line named
     */
    public static Partitioner read(XmlInput in, ApplicationSpace space) throws StorageException {
        return PartitionerStorage.FORMAT.read(in, space);
    }

    /**
     * Reads the Partitioner stored in {@code file}, with {@code space} as context.
     *
     * @throws StorageException as {@link #read(XmlInput, ApplicationSpace)}, or where the file is missing
     */
    public static Partitioner read(Path file, ApplicationSpace space) throws StorageException {
        return PartitionerStorage.FORMAT.read(file, space);
    }
}
