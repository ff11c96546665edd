package macs.ofai.learning.io.partitioner;

import java.time.Instant;
import java.time.format.DateTimeParseException;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.IdentifierException;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.data.PlainNumbers;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;
import macs.ofai.learning.partitioning.DependencyNode;
import macs.ofai.learning.partitioning.DependencySubGraph;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Restores a {@link GraphPartitioner} written by {@link GraphPartitionerWriter}, taking the
 * Clusterers' member trajectories from the ApplicationSpace it is read into. Every reference is
 * checked: a set or trajectory the space lacks, a comparator that is not registered, a label out
 * of order, a DSG whose nodes disagree on their extension — each an error naming file and line.
 */
public final class GraphPartitionerReader implements PartitionerReader {

    @Override
    public Set<Class<? extends Partitioner>> getHandledClasses() {
        return Set.of(GraphPartitioner.class);
    }

    @Override
    public Partitioner read(String className, XmlInput in, ApplicationSpace space) throws StorageException {
        in.requireChild("Part");
        Part part;
        try {
            part = Part.parse(in.text(), "Part");
        } catch (IllegalArgumentException e) {
            throw in.error(e.getMessage());
        }
        in.requireChild("MinimumSupport");
        int minimumSupport = in.intText();
        in.requireChild("ActionRelatedChannels");
        Set<String> actionRelated = new TreeSet<>();
        while (in.nextChild()) {
            expect(in, "Channel");
            try {
                actionRelated.add(Identifiers.check("<Channel>", in.text()));
            } catch (IdentifierException e) {
                throw in.error(e.getMessage());
            }
        }
        in.requireChild("ComparatorPackages");
        Set<String> packages = new TreeSet<>();
        while (in.nextChild()) {
            expect(in, "Package");
            packages.add(in.text().strip());
        }
        ClusteringThresholds thresholds = ThresholdsXml.read(in);
        if (!in.nextChild()) {
            throw in.error("missing <Sets>");
        }
        GraphPartitioner.Provenance provenance = null;
        if (in.name().equals("Provenance")) {
            try {
                int count = PlainNumbers.parseInt(in.attribute("sets"));
                if (count < 0) {
                    throw in.error("<Provenance> sets=\"" + count + "\" is negative");
                }
                provenance = new GraphPartitioner.Provenance(Identifiers.check("<Provenance> space", in.attribute("space")),
                        count, Instant.parse(in.attribute("created").strip()));
            } catch (NumberFormatException | DateTimeParseException | IdentifierException e) {
                throw in.error("bad <Provenance>: " + e.getMessage());
            }
            in.requireEnd();
            in.requireChild("Sets");
        } else {
            expect(in, "Sets");
        }
        List<String> sets = new ArrayList<>();
        while (in.nextChild()) {
            expect(in, "Set");
            String id = in.text();
            if (space.getTrajectorySet(id) == null) {
                throw in.error("TrajectorySet '" + id + "' is not in ApplicationSpace '" + space.getID() + "'");
            }
            if (!sets.isEmpty() && sets.get(sets.size() - 1).compareTo(id) >= 0) {
                throw in.error("<Set> IDs are not strictly ascending at '" + id + "'");
            }
            sets.add(id);
        }
        if (provenance != null && provenance.trajectorySets() < sets.size()) {
            throw in.error("<Provenance> counts " + provenance.trajectorySets() + " TrajectorySets, but "
                    + sets.size() + " are clustered");
        }
        GraphPartitioner g;
        try {
            g = new GraphPartitioner(part, thresholds, actionRelated, minimumSupport, packages);
        } catch (IllegalArgumentException e) {
            throw in.error(e.getMessage());
        }
        ComparatorFactory comparators = packages.isEmpty() ? ComparatorFactory.getDefault()
                : new ComparatorFactory(GraphPartitionerReader.class.getClassLoader(), packages);
        in.requireChild("Clusterers");
        List<ThresholdClusterer> clusterers = new ArrayList<>();
        while (in.nextChild()) {
            expect(in, "Clusterer");
            String trajectory = in.attribute("trajectory");
            String comparatorName = in.attribute("comparator");
            double threshold = in.parseDouble(in.attribute("threshold"), "threshold");
            Comparator<?> comparator = comparators.forName(comparatorName).orElseThrow(() ->
                    in.error("no comparator named '" + comparatorName + "' is registered"));
            String[] tokens = in.text().strip().split("\\s+");
            if (tokens.length != sets.size() || sets.isEmpty()) {
                throw in.error("Clusterer " + trajectory + " (" + comparatorName + ") has " + tokens.length
                        + " labels for " + sets.size() + " sets");
            }
            List<String> ids = new ArrayList<>();
            List<GenericTrajectory<?>> members = new ArrayList<>();
            List<Integer> labels = new ArrayList<>();
            for (int i = 0; i < tokens.length; i++) {
                int label;
                try {
                    label = PlainNumbers.parseInt(tokens[i]);
                } catch (NumberFormatException e) {
                    throw in.error("Clusterer " + trajectory + ": label '" + tokens[i] + "' is not an integer");
                }
                if (label == ThresholdClusterer.UNKNOWN) {
                    continue;
                }
                if (label < 0) {
                    throw in.error("Clusterer " + trajectory + ": label " + label + " is neither a cluster (0, 1, …)"
                            + " nor " + ThresholdClusterer.UNKNOWN + " (no such trajectory)");
                }
                TrajectorySet s = space.getTrajectorySet(sets.get(i));
                GenericTrajectory<?> t = s.trajectory(trajectory);
                if (t == null || t.getType() != comparator.getType()) {
                    throw in.error("Clusterer " + trajectory + " (" + comparatorName + "): TrajectorySet '"
                            + sets.get(i) + "' has no such trajectory of " + comparator.getType().getName());
                }
                ids.add(sets.get(i));
                members.add(t);
                labels.add(label);
            }
            try {
                clusterers.add(ThresholdClusterer.restore(trajectory, comparator, part, threshold, ids, members,
                        labels.stream().mapToInt(Integer::intValue).toArray()));
            } catch (IllegalArgumentException e) {
                throw in.error(e.getMessage());
            }
        }
        in.requireChild("DSGs");
        List<DependencySubGraph> dsgs = new ArrayList<>();
        List<Integer> dsgLines = new ArrayList<>();
        while (in.nextChild()) {
            expect(in, "DSG");
            int number = intAttribute(in, "number");
            if (number != dsgs.size()) {
                throw in.error("DSG number " + number + " where " + dsgs.size() + " was expected");
            }
            List<DependencyNode> nodes = new ArrayList<>();
            Set<String> extension = null;
            while (in.nextChild()) {
                expect(in, "Node");
                String trajectory = in.attribute("trajectory");
                String comparatorName = in.attribute("comparator");
                TreeSet<Integer> cs = new TreeSet<>();
                for (String tok : in.text().strip().split("\\s+")) {
                    int cluster;
                    try {
                        cluster = PlainNumbers.parseInt(tok);
                    } catch (NumberFormatException e) {
                        throw in.error("DSG " + number + ": cluster '" + tok + "' is not an integer");
                    }
                    if (cluster < 0) {
                        throw in.error("DSG " + number + ": cluster " + cluster + " is negative");
                    }
                    cs.add(cluster);
                }
                DependencyNode node = new DependencyNode(trajectory, comparatorName, cs);
                ThresholdClusterer c = clusterers.stream().filter(x -> x.getTrajectoryID().equals(trajectory)
                        && x.getComparatorName().equals(comparatorName)).findFirst().orElseThrow(() ->
                        in.error("DSG " + number + " names Clusterer " + trajectory + " (" + comparatorName
                                + ") which is not stored"));
                Set<String> ext = new LinkedHashSet<>();
                c.getAssignments().forEach((set, label) -> {
                    if (cs.contains(label)) {
                        ext.add(set);
                    }
                });
                if (extension == null) {
                    extension = ext;
                } else if (!extension.equals(ext)) {
                    throw in.error("DSG " + number + ": node " + node + " describes other TrajectorySets than the first node");
                }
                nodes.add(node);
            }
            if (nodes.size() < 2 || extension == null) {
                throw in.error("DSG " + number + " has fewer than two nodes");
            }
            DependencySubGraph dsg = new DependencySubGraph(number, nodes, new TreeSet<>(extension));
            if (dsg.nodes().size() != nodes.size()) {
                throw in.error("DSG " + number + " names one node twice");
            }
            dsgLines.add(in.line());
            dsgs.add(dsg);
        }
        in.requireEnd();
        try {
            g.restore(clusterers, dsgs, provenance);
        } catch (IllegalArgumentException e) {
            // name the line of the DSG at fault where the message names one
            int line = in.line();
            for (int i = 0; i < dsgLines.size(); i++) {
                if (e.getMessage() != null && e.getMessage().startsWith("DSG " + i + " ")) {
                    line = dsgLines.get(i);
                }
            }
            throw new StorageException(in.file(), line, e.getMessage(), e);
        }
        return g;
    }

    private static int intAttribute(XmlInput in, String name) throws StorageException {
        String v = in.attribute(name);
        try {
            return PlainNumbers.parseInt(v);
        } catch (NumberFormatException e) {
            throw in.error("<" + in.name() + "> attribute " + name + " is not an integer: '" + v + "'");
        }
    }

    private static void expect(XmlInput in, String name) throws StorageException {
        if (!in.name().equals(name)) {
            throw in.error("expected <" + name + ">, found <" + in.name() + ">");
        }
    }
}
