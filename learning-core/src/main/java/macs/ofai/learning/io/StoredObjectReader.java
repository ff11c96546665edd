package macs.ofai.learning.io;

import java.util.Set;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * The common shape of {@link macs.ofai.learning.io.partitioner.PartitionerReader},
 * {@link macs.ofai.learning.io.channelExtractor.ChannelExtractorReader} and
 * {@link macs.ofai.learning.io.eventCharacteriser.EventCharacteriserReader}: a reader of derived
 * objects of some classes, found by {@link java.util.ServiceLoader} through the class name the
 * stored root element carries in attribute {@code class} (no class is ever loaded by a name read
 * from a file).
 *
 * <p>Implementations need a public no-argument constructor and must be thread-safe.
 *
 * @param <T> the interface of the objects read
 */
public interface StoredObjectReader<T> {

    /** The medium this reader reads from; {@link MediaType#FILESYSTEM} unless overridden. */
    default String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    /** The exact classes this reader restores. */
    Set<Class<? extends T>> getHandledClasses();

    /**
     * Restores an object from the content of the root element.
     *
     * <p>{@code in} is on the root's start tag (its attributes readable with
     * {@link XmlInput#attribute}); the reader reads the children with {@link XmlInput#nextChild},
     * {@link XmlInput#requireChild}, {@link XmlInput#text} and friends and returns when it has
     * consumed the root's end tag (the call of {@code nextChild()} or {@code requireEnd()} that
     * reported the end of the root). Faults are reported with {@link XmlInput#error}, which names
     * file and line.
     *
     * @param className the class named by the root, one of {@link #getHandledClasses()}
     * @param space     the ApplicationSpace being read, whose TrajectorySets are already read:
     *                  a stored object refers to its TrajectorySets by ID and may resolve them here
     * @throws StorageException for malformed or inconsistent content (file and line named)
     */
    T read(String className, XmlInput in, ApplicationSpace space) throws StorageException;
}
