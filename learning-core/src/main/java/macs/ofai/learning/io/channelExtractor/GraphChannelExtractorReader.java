package macs.ofai.learning.io.channelExtractor;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.data.PlainNumbers;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.partitioner.ThresholdsXml;
import macs.ofai.learning.io.xml.XmlInput;

/** Restores a {@link GraphChannelExtractor} written by {@link GraphChannelExtractorWriter}. */
public final class GraphChannelExtractorReader implements ChannelExtractorReader {

    @Override
    public Set<Class<? extends ChannelExtractor>> getHandledClasses() {
        return Set.of(GraphChannelExtractor.class);
    }

    @Override
    public ChannelExtractor read(String className, XmlInput in, ApplicationSpace space) throws StorageException {
        try {
            in.requireChild("Type");
            ChannelExtractor.Type type = ChannelExtractor.Type.parse(in.text(), "Type");
            in.requireChild("CueMethod");
            GraphChannelExtractor.CueMethod method = GraphChannelExtractor.CueMethod.parse(in.text(), "CueMethod");
            in.requireChild("MinimumSupport");
            int minimumSupport = in.intText();
            ClusteringThresholds thresholds = ThresholdsXml.read(in);
            TreeSet<String> ignored = new TreeSet<>();
            List<Set<String>> channels = new ArrayList<>();
            List<Double> separation = new ArrayList<>();
            while (in.nextChild()) {
                if (in.name().equals("IgnoredChannel") && channels.isEmpty()) {
                    ignored.add(Identifiers.check("<IgnoredChannel>", in.text()));
                    continue;
                }
                if (!in.name().equals("Partition")) {
                    throw in.error("expected <Partition>, found <" + in.name() + ">");
                }
                int number;
                try {
                    number = PlainNumbers.parseInt(in.attribute("number"));
                } catch (NumberFormatException e) {
                    throw in.error("<Partition> attribute number is not an integer: '" + in.attribute("number") + "'");
                }
                if (number != channels.size()) {
                    throw in.error("Partition number " + number + " where " + channels.size() + " was expected");
                }
                String score = in.optionalAttribute("separation");
                if (score != null) {
                    try {
                        double v = PlainNumbers.parseDouble(score);
                        if (!(v >= 0 && v <= 1)) {
                            throw new NumberFormatException();
                        }
                        separation.add(v);
                    } catch (NumberFormatException e) {
                        throw in.error("<Partition> attribute separation is not a number in [0, 1]: '" + score + "'");
                    }
                } else {
                    separation.add(Double.NaN);
                }
                TreeSet<String> cs = new TreeSet<>();
                while (in.nextChild()) {
                    if (!in.name().equals("Channel")) {
                        throw in.error("expected <Channel>, found <" + in.name() + ">");
                    }
                    cs.add(Identifiers.check("<Channel>", in.text()));
                }
                channels.add(cs);
            }
            GraphChannelExtractor g = new GraphChannelExtractor(type, method, thresholds, minimumSupport, ignored);
            boolean scored = separation.stream().anyMatch(v -> !Double.isNaN(v));
            g.restore(channels, scored ? separation.stream().mapToDouble(Double::doubleValue).toArray() : new double[0]);
            return g;
        } catch (IllegalArgumentException e) {
            throw in.error(e.getMessage());
        }
    }
}
