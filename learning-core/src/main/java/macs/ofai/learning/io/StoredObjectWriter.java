package macs.ofai.learning.io;

import java.io.IOException;
import java.util.Set;

import macs.ofai.learning.io.xml.XmlOutput;

/**
 * The common shape of {@link macs.ofai.learning.io.partitioner.PartitionerWriter},
 * {@link macs.ofai.learning.io.channelExtractor.ChannelExtractorWriter} and
 * {@link macs.ofai.learning.io.eventCharacteriser.EventCharacteriserWriter}: a writer of the
 * state of derived objects of some classes, found by {@link java.util.ServiceLoader}.
 *
 * <p>The stored document's root element (e.g. {@code <Partitioner class="…GraphPartitioner">}) is
 * written by the caller, with the object's class name as attribute {@code class}; the writer
 * writes the root's content only. The matching reader is then found by that class name.
 *
 * <p>Implementations need a public no-argument constructor and must be thread-safe (one instance
 * may serve several writes); they should record what made the object (parameters, provenance).
 *
 * @param <T> the interface of the objects written (Partitioner, ChannelExtractor, EventCharacteriser)
 */
public interface StoredObjectWriter<T> {

    /** The medium this writer stores to; {@link MediaType#FILESYSTEM} unless overridden. */
    default String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    /** The exact classes whose instances this writer stores (subclasses are not implied). */
    Set<Class<? extends T>> getHandledClasses();

    /**
     * Writes the state of {@code object} as the content of the root element, which {@code out}
     * has open: elements and text via {@link XmlOutput#start}, {@link XmlOutput#element},
     * {@link XmlOutput#end}; every element it opens it must close. Attributes may be added to the
     * root element first ({@link XmlOutput#attribute}), except {@code class}.
     *
     * @param object an instance of one of {@link #getHandledClasses()}
     * @throws IOException where the object cannot be stored (name what and why) or writing fails
     */
    void write(T object, XmlOutput out) throws IOException;
}
