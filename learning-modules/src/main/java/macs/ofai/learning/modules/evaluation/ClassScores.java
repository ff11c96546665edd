package macs.ofai.learning.modules.evaluation;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * Per-class precision, recall and F1 of predictions against the truth, the confusion matrix and
 * the macro-F1 (the mean F1 over the classes that occur in the truth; a class never predicted has
 * recall 0 and F1 0; a prediction of a class that is in no truth, such as {@link #UNKNOWN}, is
 * wrong for its set's class and counts in no macro average).
 *
 * @param classes   the classes of the truth, in order
 * @param predicted the classes predicted that are not in the truth, in order (e.g. "unknown")
 * @param confusion truth class → predicted class → number of sets
 * @param perClass  truth class → its scores
 * @param accuracy  the share of sets predicted right
 * @param macroF1   the mean of the F1 over {@code classes}
 */
public record ClassScores(List<String> classes, List<String> predicted, Map<String, Map<String, Integer>> confusion,
        Map<String, Score> perClass, double accuracy, double macroF1) {

    /** The answer "unknown situation". */
    public static final String UNKNOWN = "unknown";

    /** One class's scores; precision is NaN where the class was never predicted. */
    public record Score(int support, int predicted, int right, double precision, double recall, double f1) {
    }

    /**
     * The scores of {@code predictions} (null entries: no prediction, counted as {@link #UNKNOWN})
     * against {@code truth}, set by set.
     *
     * @throws IllegalArgumentException where the lists differ in length or are empty
     */
    public static ClassScores of(List<String> truth, List<String> predictions) {
        if (truth.size() != predictions.size() || truth.isEmpty()) {
            throw new IllegalArgumentException(truth.size() + " truths and " + predictions.size() + " predictions");
        }
        SortedSet<String> classes = new TreeSet<>(truth);
        SortedSet<String> others = new TreeSet<>();
        Map<String, Map<String, Integer>> confusion = new TreeMap<>();
        int right = 0;
        for (int i = 0; i < truth.size(); i++) {
            String t = truth.get(i);
            String p = predictions.get(i) == null ? UNKNOWN : predictions.get(i);
            if (!classes.contains(p)) {
                others.add(p);
            }
            confusion.computeIfAbsent(t, k -> new TreeMap<>()).merge(p, 1, Integer::sum);
            right += t.equals(p) ? 1 : 0;
        }
        Map<String, Score> per = new LinkedHashMap<>();
        double f1sum = 0;
        for (String c : classes) {
            int support = 0;
            int predicted = 0;
            int hits = 0;
            for (int i = 0; i < truth.size(); i++) {
                boolean isT = truth.get(i).equals(c);
                boolean isP = c.equals(predictions.get(i));
                support += isT ? 1 : 0;
                predicted += isP ? 1 : 0;
                hits += isT && isP ? 1 : 0;
            }
            double precision = predicted == 0 ? Double.NaN : (double) hits / predicted;
            double recall = (double) hits / support;
            double f1 = hits == 0 ? 0 : 2.0 * hits / (support + predicted);
            per.put(c, new Score(support, predicted, hits, precision, recall, f1));
            f1sum += f1;
        }
        return new ClassScores(new ArrayList<>(classes), new ArrayList<>(others), confusion, per,
                (double) right / truth.size(), f1sum / classes.size());
    }

    /** The number of sets of truth {@code t} predicted as {@code p}. */
    public int count(String t, String p) {
        return confusion.getOrDefault(t, Map.of()).getOrDefault(p, 0);
    }
}
