package macs.ofai.learning.io.partitioner;

import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.learning.io.StoredObjectFormat;

/** The stored form of Partitioners: root element {@code <Partitioner>}, files under {@code partitioners/}. */
public final class PartitionerStorage {
    /** The folder of an ApplicationSpace that holds its Partitioners. */
    public static final String FOLDER = "partitioners";

    /** The root element name and the writer/reader choice. */
    public static final StoredObjectFormat<Partitioner, PartitionerWriter, PartitionerReader> FORMAT =
            new StoredObjectFormat<>("Partitioner", Partitioner.class, PartitionerWriter.class, PartitionerReader.class);

    private PartitionerStorage() {
    }
}
