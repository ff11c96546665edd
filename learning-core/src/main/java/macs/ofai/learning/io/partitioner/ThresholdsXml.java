package macs.ofai.learning.io.partitioner;

import java.io.IOException;
import java.util.Map;

import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * The stored form of {@link ClusteringThresholds}, shared by the writers of the clustering-based
 * partitioner and channel extractor:
 * {@code <Thresholds><Comparator name="…">0.2</Comparator><Channel id="…" comparator="…">0.1</Channel></Thresholds>}.
 */
public final class ThresholdsXml {
    private ThresholdsXml() {
    }

    /** Writes the element {@code <Thresholds>} with every override. */
    public static void write(ClusteringThresholds thresholds, XmlOutput out) throws IOException {
        out.start("Thresholds");
        for (Map.Entry<String, Double> e : thresholds.comparatorOverrides().entrySet()) {
            out.start("Comparator").attribute("name", e.getKey()).text(Double.toString(e.getValue())).end();
        }
        for (Map.Entry<String, Map<String, Double>> ch : thresholds.channelOverrides().entrySet()) {
            for (Map.Entry<String, Double> e : ch.getValue().entrySet()) {
                out.start("Channel").attribute("id", ch.getKey()).attribute("comparator", e.getKey())
                        .text(Double.toString(e.getValue())).end();
            }
        }
        out.end();
    }

    /**
     * Reads the element {@code <Thresholds>}, which must be the next child.
     *
     * @throws StorageException naming file and line for anything else or a bad value
     */
    public static ClusteringThresholds read(XmlInput in) throws StorageException {
        in.requireChild("Thresholds");
        ClusteringThresholds thresholds = ClusteringThresholds.defaults();
        while (in.nextChild()) {
            try {
                switch (in.name()) {
                    case "Comparator" -> {
                        String name = in.attribute("name");
                        thresholds.forComparator(name, in.doubleText());
                    }
                    case "Channel" -> {
                        String id = in.attribute("id");
                        String comparator = in.attribute("comparator");
                        thresholds.forChannel(id, comparator, in.doubleText());
                    }
                    default -> throw in.error("unexpected <" + in.name() + "> in <Thresholds>");
                }
            } catch (IllegalArgumentException e) {
                throw in.error(e.getMessage());
            }
        }
        return thresholds;
    }
}
