package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;

/**
 * {@code status --until SPACE} waits for a whole learning round (issue 29, item 3): its text once
 * listed one EventCharacteriser where the JSON a few seconds later listed two, the CUE one that
 * predict needs among them. A round is whole when the deployment's every extraction and
 * characterisation module has stored its object since the partitioner, and the repository's run
 * was made from that partitioner's sets with every one of those characterisers.
 */
class StatusUntilTest {

    private static Map<String, Object> object(String name, String learned) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("name", name);
        m.put("learned", learned);
        return m;
    }

    private static Map<String, Object> module(String type) {
        return new LinkedHashMap<>(Map.of("type", type));
    }

    private final List<Object> extractors = new ArrayList<>();
    private final List<Object> characterisers = new ArrayList<>();
    private final List<Object> behaviours = new ArrayList<>();

    private Map<String, Object> report() {
        Map<String, Object> partitioner = object("GraphPartitioner", "2026-12-25T02:00:00Z");
        partitioner.put("sets", 40L);
        Map<String, Object> space = new LinkedHashMap<>();
        space.put("space", "drive-forward");
        space.put("partitioners", List.of(partitioner));
        space.put("channelExtractors", extractors);
        space.put("eventCharacterisers", characterisers);
        Map<String, Object> repository = new LinkedHashMap<>();
        repository.put("behaviours", behaviours);
        Map<String, Object> r = new LinkedHashMap<>();
        String e = "macs.ofai.learning.modules.RelevantSensorChannelExtractionModule";
        String c = "macs.ofai.learning.modules.EventCharacterisationModule";
        r.put("modules", List.of(module(e), module(e), module(c), module(c), module("other")));
        r.put("applicationSpaces", List.of(space));
        r.put("repositories", List.of(repository));
        return r;
    }

    private void repository(long sets, String... used) {
        behaviours.clear();
        Map<String, Object> b = new LinkedHashMap<>();
        b.put("behaviour", "drive-forward");
        b.put("affordances", 3L);
        b.put("partitioner", "GraphPartitioner");
        b.put("trajectorySets", sets);
        b.put("characterisers", List.of(used));
        behaviours.add(b);
    }

    @Test
    void aRoundIsWholeOnlyWithEveryCharacteriserInTheRepository() {
        extractors.add(object("Outcome", "2026-12-25T02:00:01Z"));
        extractors.add(object("Cue", "2026-12-25T02:00:01Z"));
        characterisers.add(object("Proto-Outcome", "2026-12-25T02:00:02Z"));
        repository(40, "Proto-Outcome");
        assertFalse(StatusReport.learned(report(), "drive-forward"), "one characteriser of two");
        characterisers.add(object("Proto-Cue", "2025-12-25T02:00:02Z"));
        assertFalse(StatusReport.learned(report(), "drive-forward"), "the second is of an earlier round");
        characterisers.set(1, object("Proto-Cue", "2026-12-25T02:00:03Z"));
        assertFalse(StatusReport.learned(report(), "drive-forward"), "the repository has not got the second yet");
        repository(36, "Proto-Cue", "Proto-Outcome");
        assertFalse(StatusReport.learned(report(), "drive-forward"), "the repository's run is of an earlier partitioning");
        repository(40, "Proto-Cue", "Proto-Outcome");
        assertTrue(StatusReport.learned(report(), "drive-forward"));
        assertFalse(StatusReport.learned(report(), "lift"), "another space");
    }
}
