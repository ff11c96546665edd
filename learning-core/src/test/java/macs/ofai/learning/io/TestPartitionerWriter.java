package macs.ofai.learning.io;

import java.io.IOException;
import java.util.Set;

import macs.ofai.learning.io.partitioner.PartitionerWriter;
import macs.ofai.learning.io.xml.XmlOutput;
import macs.ofai.learning.partitioning.Partitioner;

/** Stores a {@link TestPartitioner}. */
public final class TestPartitionerWriter implements PartitionerWriter {
    @Override
    public Set<Class<? extends Partitioner>> getHandledClasses() {
        return Set.of(TestPartitioner.class);
    }

    @Override
    public void write(Partitioner object, XmlOutput out) throws IOException {
        TestPartitioner p = (TestPartitioner) object;
        out.attribute("part", p.getPart().name());
        out.element("Note", p.note());
        for (int i = 0; i < p.getNumberOfPartitions(); i++) {
            out.start("Partition").attribute("number", Integer.toString(i));
            for (String id : p.getMembers(i)) {
                out.element("TrajectorySet", id);
            }
            out.end();
        }
    }
}
