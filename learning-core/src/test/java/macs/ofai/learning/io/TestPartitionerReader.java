package macs.ofai.learning.io;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.io.partitioner.PartitionerReader;
import macs.ofai.learning.io.xml.XmlInput;
import macs.ofai.learning.partitioning.Partitioner;

/** Reads a {@link TestPartitioner}, checking that every referenced TrajectorySet is in the space. */
public final class TestPartitionerReader implements PartitionerReader {
    @Override
    public Set<Class<? extends Partitioner>> getHandledClasses() {
        return Set.of(TestPartitioner.class);
    }

    @Override
    public Partitioner read(String className, XmlInput in, ApplicationSpace space) throws StorageException {
        Part part;
        try {
            part = Part.valueOf(in.attribute("part"));
        } catch (IllegalArgumentException e) {
            throw in.error("bad part " + in.attribute("part"));
        }
        in.requireChild("Note");
        String note = in.text();
        List<Set<String>> partitions = new ArrayList<>();
        while (in.nextChild()) {
            if (!in.name().equals("Partition")) {
                throw in.error("expected <Partition>, found <" + in.name() + ">");
            }
            Set<String> members = new TreeSet<>();
            while (in.nextChild()) {
                String id = in.text();
                if (space.getTrajectorySet(id) == null) {
                    throw in.error("TrajectorySet '" + id + "' is not in ApplicationSpace '" + space.getID() + "'");
                }
                members.add(id);
            }
            partitions.add(members);
        }
        return new TestPartitioner(part, note, partitions);
    }
}
