package macs.ofai.bench.modules;

import java.io.IOException;
import java.io.ObjectOutputStream;
import java.io.OutputStream;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.SyntheticSpaces;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.EventCharacterisationModule;
import macs.ofai.learning.modules.PartitioningModule;
import macs.ofai.learning.modules.RelevantSensorChannelExtractionModule;
import macs.ofai.learning.modules.SpaceReplica;
import macs.ofai.tools.ParameterProvider;

/**
 * What one learning round ships from the ApplicationSpacesModule, before and after the narrow
 * calls (issue 26 item 2), counted as the serialised bytes of what each call returns (RMI sends
 * exactly that stream). A space of N synthetic sets (SyntheticSpaces.lift: 16 channels × 256
 * samples) is learned once by the deployment's modules (partitioning, OUTCOME and CUE channel
 * extraction, characterisation); then K sets arrive and a second round runs. Before: each of the
 * five learning calls (partitioning, two extractions, characterisation, data supply) fetched the
 * whole space. After: the four learning modules fetch the sets added since their copy's revision
 * and the derived objects, data supply the derived objects alone.
 *
 * <pre>java -cp bench/target/benchmarks.jar macs.ofai.bench.modules.RoundBytes [N=1000] [K=50]</pre>
 */
public final class RoundBytes {
    private RoundBytes() {
    }

    public static void main(String[] args) throws Exception {
        int n = args.length > 0 ? Integer.parseInt(args[0]) : 1000;
        int k = args.length > 1 ? Integer.parseInt(args[1]) : 50;
        ApplicationSpace all = SyntheticSpaces.lift(n + k, 16, 256, 0.01, 1);
        List<TrajectorySet> sets = List.copyOf(all.getTrajectorySets());
        String space = all.getID();
        ApplicationSpacesModule asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "bytes"),
                "ApplicationSpacesModule"));
        for (TrajectorySet s : sets.subList(0, n)) {
            asm.addTrajectorySet(space, s);
        }
        PartitioningModule pm = new PartitioningModule(ParameterProvider.of(Map.of("Part", "POST",
                "Partitioner", "macs.ofai.learning.partitioning.GraphPartitioner"), "GraphPartitioner"));
        RelevantSensorChannelExtractionModule outcome = new RelevantSensorChannelExtractionModule(ParameterProvider.of(
                Map.of("Type", "OUTCOME", "ChannelExtractor", "macs.ofai.learning.channelExtraction.GraphChannelExtractor"),
                "RelevantSensorChannelExtractionModule"));
        RelevantSensorChannelExtractionModule cue = new RelevantSensorChannelExtractionModule(ParameterProvider.of(
                Map.of("Type", "CUE", "ChannelExtractor", "macs.ofai.learning.channelExtraction.GraphChannelExtractor"),
                "RelevantSensorChannelExtractionModuleCue"));
        EventCharacterisationModule ec = new EventCharacterisationModule(ParameterProvider.of(Map.of(),
                "EventCharacteriserModule"));
        round(asm, space, pm, outcome, cue, ec);
        long copyRevision = asm.getRevision(space);
        for (TrajectorySet s : sets.subList(n, n + k)) {
            asm.addTrajectorySet(space, s);
        }
        long whole = bytes(asm.getApplicationSpace(space));
        long since = bytes(asm.getTrajectorySetsSince(space, copyRevision));
        long derived = bytes(asm.getDerivedObjects(space));
        long before = 5 * whole;
        long after = 4 * (since + derived) + derived;
        round(asm, space, pm, outcome, cue, ec);
        System.out.printf(Locale.ROOT, "RoundBytes: %d sets + %d new; the whole space %,d bytes, the %d new sets %,d,"
                + " the derived objects %,d%n", n, k, whole, k, since, derived);
        System.out.printf(Locale.ROOT, "RoundBytes: a round ships %,d bytes before (5 whole copies), %,d after"
                + " (4 × (new sets + derived objects) + derived objects): %.1f× fewer%n", before, after,
                (double) before / after);
        SpaceReplica check = new SpaceReplica(space);
        check.refresh(asm);
        System.out.printf(Locale.ROOT, "RoundBytes: whole copies handed out by the module during the rounds: %d%n",
                asm.wholeCopies() - 1);
        asm.close();
    }

    private static void round(ApplicationSpacesModule asm, String space, PartitioningModule pm,
            RelevantSensorChannelExtractionModule outcome, RelevantSensorChannelExtractionModule cue,
            EventCharacterisationModule ec) throws Exception {
        pm.partition(asm, space);
        outcome.extractRelevantSensorChannels(asm, space, null);
        cue.extractRelevantSensorChannels(asm, space, null);
        ec.characteriseEvents(asm, space, null, "RelevantSensorChannelExtractionModule");
    }

    private static long bytes(Object o) throws IOException {
        long[] n = {0};
        try (ObjectOutputStream out = new ObjectOutputStream(new OutputStream() {
            @Override
            public void write(int b) {
                n[0]++;
            }

            @Override
            public void write(byte[] b, int off, int len) {
                n[0] += len;
            }
        })) {
            out.writeObject(o);
        }
        return n[0];
    }
}
