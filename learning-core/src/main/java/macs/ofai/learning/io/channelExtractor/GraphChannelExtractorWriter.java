package macs.ofai.learning.io.channelExtractor;

import java.io.IOException;
import java.util.Set;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.io.partitioner.ThresholdsXml;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * Stores a {@link GraphChannelExtractor}: its options and the relevant channels of each partition.
 *
 * <pre>{@code
 * <ChannelExtractor class="macs.ofai.learning.channelExtraction.GraphChannelExtractor">
 *   <Type>OUTCOME</Type> <CueMethod>PREDICTIVE</CueMethod> <MinimumSupport>2</MinimumSupport>
 *   <Thresholds>…as for the GraphPartitioner…</Thresholds>
 *   <IgnoredChannel>odometry x</IgnoredChannel>…        (none or more)
 *   <Partition number="0" separation="0.98"><Channel>Channel A</Channel><Channel>Index Channel</Channel></Partition>
 * </ChannelExtractor>
 * }</pre>
 * {@code separation} (DISCRIMINATIVE cues: how well they tell the partition's sets from the others)
 * only where it was scored.
 */
public final class GraphChannelExtractorWriter implements ChannelExtractorWriter {

    @Override
    public Set<Class<? extends ChannelExtractor>> getHandledClasses() {
        return Set.of(GraphChannelExtractor.class);
    }

    @Override
    public void write(ChannelExtractor object, XmlOutput out) throws IOException {
        GraphChannelExtractor g = (GraphChannelExtractor) object;
        out.element("Type", g.getType().name());
        out.element("CueMethod", g.getCueMethod().name());
        out.element("MinimumSupport", g.getMinimumSupport());
        ThresholdsXml.write(g.getThresholds(), out);
        for (String c : g.getIgnoredChannels()) {
            out.element("IgnoredChannel", c);
        }
        for (int p = 0; p < g.getNumberOfPartitions(); p++) {
            out.start("Partition").attribute("number", Integer.toString(p));
            if (!Double.isNaN(g.getSeparation(p))) {
                out.attribute("separation", Double.toString(g.getSeparation(p)));
            }
            for (String c : g.getRelevantChannels(p)) {
                out.element("Channel", c);
            }
            out.end();
        }
    }
}
