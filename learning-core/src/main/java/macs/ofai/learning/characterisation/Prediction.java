package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.io.Serializable;
import java.util.Arrays;

/**
 * What a {@link NeuralNetworkEventCharacteriser} expects of a TrajectorySet: the outcome partition
 * with the highest probability, and the probability of every partition.
 *
 * @param partition     the most probable partition (the lower number on a tie)
 * @param probabilities the probability of each partition 0, 1, …: non-negative, summing to 1
 */
public record Prediction(int partition, double[] probabilities) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public Prediction {
        probabilities = probabilities.clone();
        if (partition < 0 || partition >= probabilities.length) {
            throw new IllegalArgumentException("partition " + partition + " outside 0.." + (probabilities.length - 1));
        }
    }

    /** The probabilities (a copy). */
    @Override
    public double[] probabilities() {
        return probabilities.clone();
    }

    /** The probability of {@code p}. */
    public double probability(int p) {
        return probabilities[p];
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Prediction p && partition == p.partition && Arrays.equals(probabilities, p.probabilities);
    }

    @Override
    public int hashCode() {
        return partition * 31 + Arrays.hashCode(probabilities);
    }

    @Override
    public String toString() {
        return "Prediction[partition " + partition + ", " + Arrays.toString(probabilities) + "]";
    }
}
