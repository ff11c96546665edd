package macs.ofai.learning.io.partitioner;

import java.io.IOException;
import java.util.Set;

import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.learning.io.StoredObjectWriter;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * Stores the state of Partitioners of some classes (spec 2.3). Register an implementation in
 * {@code META-INF/services/macs.ofai.learning.io.partitioner.PartitionerWriter}; it needs a public no-argument
 * constructor and must be thread-safe.
 *
 * <p>The caller writes the document and its root element {@code <Partitioner class="…">} (the class
 * of the object); {@link #write} writes the root's content with the {@link XmlOutput} helper,
 * which escapes text and refuses what XML cannot hold. The matching {@link PartitionerReader} reads it
 * back.
 */
public interface PartitionerWriter extends StoredObjectWriter<Partitioner> {

    /** The exact Partitioner classes this writer stores. */
    @Override
    Set<Class<? extends Partitioner>> getHandledClasses();

    /**
     * Writes the state of {@code object} as the content of the open root element.
     *
     * @throws IOException where the object cannot be stored (say what and why) or writing fails
     */
    @Override
    void write(Partitioner object, XmlOutput out) throws IOException;
}
