package macs.ofai.learning.io.partitioner;

import java.util.Set;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.StoredObjectReader;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * Restores Partitioners of some classes from what the matching {@link PartitionerWriter} stored (spec 2.3).
 * Register an implementation in
 * {@code META-INF/services/macs.ofai.learning.io.partitioner.PartitionerReader}; it needs a public no-argument
 * constructor and must be thread-safe. It is chosen by the class name in attribute {@code class}
 * of the root element, compared with {@link #getHandledClasses()} (never loaded by name).
 */
public interface PartitionerReader extends StoredObjectReader<Partitioner> {

    /** The exact Partitioner classes this reader restores. */
    @Override
    Set<Class<? extends Partitioner>> getHandledClasses();

    /**
     * Restores a Partitioner from the root element's content. {@code in} is on the root's start tag;
     * read the children ({@link XmlInput#requireChild}, {@link XmlInput#text}, …) and return
     * after the root's end tag was reported ({@link XmlInput#requireEnd()}).
     *
     * @param className the class named by the root, one of {@link #getHandledClasses()}
     * @param space     the ApplicationSpace being read; its TrajectorySets are already read, so
     *                  references to them by ID can be resolved (and checked) here
     * @throws StorageException for malformed or inconsistent content, via {@link XmlInput#error}
     *                          (names file and line)
     */
    @Override
    Partitioner read(String className, XmlInput in, ApplicationSpace space) throws StorageException;
}
