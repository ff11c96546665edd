package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.repository.AffordanceEvent;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.CuePrediction;

/**
 * Who answers {@code predict} (DESIGN 13, issue 23): the neural network where its held-out accuracy
 * beats the cue events' cross-validated accuracy, the cue events otherwise; the cue event and
 * "unknown" come from the cue events either way. On {@link SyntheticBehaviour} (the outcome follows
 * the channel "Cue"; "Distractor" says nothing of it): cue events learned on the distractor against
 * a network on the cue, and the other way round, each scored on 100 fresh sets of another seed.
 */
class CuePredictionNetworkTest {

    private static BehaviourAffordances entry(PrototypeEventCharacteriser prototypes, NeuralNetworkEventCharacteriser net) {
        return new BehaviourAffordances("lift", "m", "P", 1, 400, List.of(), List.of(),
                Map.of("EventCharacteriserModule-Cue", prototypes, "EventCharacteriserModule-Network", net));
    }

    private static PrototypeEventCharacteriser prototypes(ApplicationSpace space, LabelPartitioner p, String channel) {
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser();
        c.characterise(space, p, NeuralNetworkEventCharacteriserTest.cues(channel));
        assertTrue(c.getCueModel().isPresent(), "no cue events learned on " + channel);
        return c;
    }

    private static NeuralNetworkEventCharacteriser network(ApplicationSpace space, LabelPartitioner p, String channel) {
        NeuralNetworkEventCharacteriser n = new NeuralNetworkEventCharacteriser();
        n.characterise(space, p, NeuralNetworkEventCharacteriserTest.cues(channel));
        return n;
    }

    @Test
    void theNetworkAnswersWhereItDoesBetterHeldOut() throws Exception {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 400, true);
        LabelPartitioner p = NeuralNetworkEventCharacteriserTest.labels(space);
        PrototypeEventCharacteriser blind = prototypes(space, p, SyntheticBehaviour.DISTRACTOR);
        NeuralNetworkEventCharacteriser net = network(space, p, SyntheticBehaviour.CUE);
        double cueAccuracy = blind.getCueModel().orElseThrow().getValidationAccuracy();
        double netAccuracy = net.getTestAccuracy().orElseThrow();
        assertTrue(netAccuracy > cueAccuracy, "network " + netAccuracy + ", cue events " + cueAccuracy);
        BehaviourAffordances entry = entry(blind, net);
        int right = 0;
        for (TrajectorySet s : SyntheticBehaviour.generate(4242, 100, true).getTrajectorySets()) {
            CuePrediction answer = CuePrediction.of(entry, s, "fresh set " + s.getID());
            assertEquals("neural network", answer.method());
            assertEquals("EventCharacteriserModule-Network", answer.characteriser());
            Prediction own = net.predict(s);
            for (CuePrediction.Outcome o : answer.outcomes()) {
                assertEquals(own.probability(o.partition()), o.probability(), 1e-12, s.getID());
            }
            // the cue event still comes from the cue events
            CueModel.Answer cue = blind.getCueModel().orElseThrow().answer(s);
            assertEquals(AffordanceEvent.idOf("lift", "P", cue.event().number(), AffordanceEvent.Kind.CUE), answer.cueEvent());
            assertEquals(cue.unknown(), answer.unknown());
            right += answer.outcome().partition() == p.partitionOf(s) ? 1 : 0;
        }
        assertTrue(right >= 90, right + " of 100 fresh sets foreseen by the network");
    }

    @Test
    void theCueEventsAnswerWhereTheNetworkDoesWorse() throws Exception {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 400, true);
        LabelPartitioner p = NeuralNetworkEventCharacteriserTest.labels(space);
        PrototypeEventCharacteriser seeing = prototypes(space, p, SyntheticBehaviour.CUE);
        NeuralNetworkEventCharacteriser blind = network(space, p, SyntheticBehaviour.DISTRACTOR);
        assertTrue(blind.getTestAccuracy().orElseThrow() < seeing.getCueModel().orElseThrow().getValidationAccuracy());
        BehaviourAffordances entry = entry(seeing, blind);
        int right = 0;
        for (TrajectorySet s : SyntheticBehaviour.generate(4242, 100, true).getTrajectorySets()) {
            CuePrediction answer = CuePrediction.of(entry, s, "fresh set " + s.getID());
            assertEquals("cue events", answer.method());
            assertEquals("EventCharacteriserModule-Cue", answer.characteriser());
            CueModel.Answer cue = seeing.getCueModel().orElseThrow().answer(s);
            assertEquals(cue.outcome(), answer.outcome().partition());
            assertEquals(cue.confidence(), answer.confidence(), 1e-12);
            right += answer.outcome().partition() == p.partitionOf(s) ? 1 : 0;
        }
        assertTrue(right >= 90, right + " of 100 fresh sets foreseen by the cue events");
    }
}
