package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import macs.ofai.learning.characterisation.CueModel;
import macs.ofai.learning.characterisation.EventCharacterisationException;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.characterisation.Prediction;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.data.TrajectorySet;

/**
 * What a behaviour will do, foreseen from a new TrajectorySet's pre-application view (spec 4.2,
 * 5.1.5; DESIGN 13): the outcome events with their probabilities, the cue event the view belongs
 * to, how many applications that knowledge rests on, how sure it is, and whether the situation is
 * unknown (spec 5.1.6's empty answer: the view is far from every cue prototype).
 *
 * <p>Who answers ({@link #of}): the cue events a PrototypeEventCharacteriser learned on CUE
 * channels ({@link CueModel}); where the behaviour's entry also holds a characterised
 * NeuralNetworkEventCharacteriser whose held-out accuracy is higher than the cue events'
 * cross-validated accuracy, the network gives the outcome probabilities (the cue event and
 * "unknown" still come from the cue events). An entry without cue events (learned before them)
 * is answered by the nearest cue event of its trajectory prototypes ({@link CueMatch}) with the
 * outcomes of its relations, by their support.
 *
 * @param behaviour     the behaviour
 * @param method        {@code cue events}, {@code neural network} or {@code cue prototypes}
 * @param characteriser the EventCharacteriser that answered
 * @param cueEvent      the ID of the cue event of the view, or null
 * @param cueDistance   the distance of the view to that cue event's nearest prototype (NaN where none)
 * @param cueProbability the probability that the view is of that cue event (NaN where unknown)
 * @param unknown       whether the situation is unknown (then the outcomes are the nearest guess)
 * @param outcomes      the outcome events by falling probability (the lower partition first on a tie)
 * @param support       the number of applications of the cue event
 */
public record CuePrediction(String behaviour, String method, String characteriser, String cueEvent, double cueDistance,
        double cueProbability, boolean unknown, List<Outcome> outcomes, int support) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** One outcome event and its probability. */
    public record Outcome(String event, int partition, double probability) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;
    }

    public CuePrediction {
        outcomes = List.copyOf(outcomes);
        if (outcomes.isEmpty()) {
            throw new IllegalArgumentException("a prediction without outcomes");
        }
    }

    /** The most probable outcome. */
    public Outcome outcome() {
        return outcomes.get(0);
    }

    /** The probability of the most probable outcome. */
    public double confidence() {
        return outcomes.get(0).probability();
    }

    /**
     * The prediction of {@code entry}'s behaviour for {@code set} (see the class comment).
     *
     * @param where where the set came from, for the messages
     * @throws CueMatch.CueException where the set lacks a cue channel or its pre-application part,
     *                               or the entry has nothing to foresee with
     */
    public static CuePrediction of(BehaviourAffordances entry, TrajectorySet set, String where) throws CueMatch.CueException {
        String cueName = null;
        CueModel model = null;
        for (Map.Entry<String, EventCharacteriser> e : entry.characterisers().entrySet()) {
            if (e.getValue() instanceof PrototypeEventCharacteriser p && p.isCharacterised() && p.getCueModel().isPresent()) {
                cueName = e.getKey();
                model = p.getCueModel().get();
                break;
            }
        }
        if (model == null) {
            return fromPrototypes(entry, set, where);
        }
        CueModel.Answer a;
        try {
            a = model.answer(set);
        } catch (EventCharacterisationException x) {
            throw new CueMatch.CueException(where + ": " + x.getMessage(), x);
        }
        String cueID = AffordanceEvent.idOf(entry.behaviour(), entry.partitioner(), a.event().number(),
                AffordanceEvent.Kind.CUE);
        String name = cueName;
        String method = "cue events";
        TreeMap<Integer, Double> probabilities = new TreeMap<>(a.outcomes());
        NeuralNetworkEventCharacteriser net = betterNetwork(entry, model.getValidationAccuracy());
        if (net != null) {
            try {
                Prediction p = net.predict(set);
                probabilities.clear();
                for (int k = 0; k < p.probabilities().length; k++) {
                    if (p.probability(k) > 0) {
                        probabilities.put(k, p.probability(k));
                    }
                }
                method = "neural network";
                name = networkName(entry, net);
            } catch (EventCharacterisationException x) {
                throw new CueMatch.CueException(where + ": " + x.getMessage(), x);
            }
        }
        return new CuePrediction(entry.behaviour(), method, name, cueID, a.distance(), a.cueProbability(), a.unknown(),
                outcomes(entry, probabilities), a.event().support());
    }

    /** The characterised network of {@code entry} whose held-out accuracy beats {@code accuracy}, or null. */
    private static NeuralNetworkEventCharacteriser betterNetwork(BehaviourAffordances entry, double accuracy) {
        NeuralNetworkEventCharacteriser best = null;
        double bestAccuracy = accuracy;
        for (EventCharacteriser c : entry.characterisers().values()) {
            if (c instanceof NeuralNetworkEventCharacteriser n && n.isCharacterised() && n.getTestAccuracy().isPresent()
                    && n.getTestAccuracy().getAsDouble() > bestAccuracy) {
                best = n;
                bestAccuracy = n.getTestAccuracy().getAsDouble();
            }
        }
        return best;
    }

    private static String networkName(BehaviourAffordances entry, EventCharacteriser c) {
        for (Map.Entry<String, EventCharacteriser> e : entry.characterisers().entrySet()) {
            if (e.getValue() == c) {
                return e.getKey();
            }
        }
        return "?";
    }

    private static List<Outcome> outcomes(BehaviourAffordances entry, Map<Integer, Double> probabilities) {
        List<Outcome> out = new ArrayList<>();
        probabilities.forEach((k, p) -> out.add(new Outcome(AffordanceEvent.idOf(entry.behaviour(), entry.partitioner(), k,
                AffordanceEvent.Kind.OUTCOME), k, p)));
        out.sort(Comparator.comparingDouble(Outcome::probability).reversed().thenComparingInt(Outcome::partition));
        return out;
    }

    /** An entry learned before cue events: the nearest cue event by its prototypes, its relations' outcomes by support. */
    private static CuePrediction fromPrototypes(BehaviourAffordances entry, TrajectorySet set, String where)
            throws CueMatch.CueException {
        CueMatch m = CueMatch.nearest(entry, set, where);
        TreeMap<Integer, Double> shares = new TreeMap<>();
        int total = 0;
        for (AffordanceRelation r : entry.relations()) {
            if (m.event().id().equals(r.cueEventID())) {
                AffordanceEvent o = entry.event(r.outcomeEventID());
                if (o != null) {
                    shares.merge(o.partition(), (double) r.support(), Double::sum);
                    total += r.support();
                }
            }
        }
        if (shares.isEmpty()) {
            throw new CueMatch.CueException("behaviour '" + entry.behaviour() + "': cue event " + m.event().id()
                    + " relates to no outcome event");
        }
        int sum = total;
        shares.replaceAll((k, v) -> v / sum);
        return new CuePrediction(entry.behaviour(), "cue prototypes", String.join(",", m.event().characterisers()),
                m.event().id(), m.distance(), Double.NaN, false, outcomes(entry, shares), m.event().support());
    }
}
