package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;

/**
 * When a DSG is doubtful: its affordances were used at least {@code minimumUses} times and more
 * than {@code failureRate} of those predictions failed.
 *
 * @param failureRate the failed fraction beyond which a DSG is doubtful, in [0, 1)
 * @param minimumUses the least number of reported uses before a DSG can be judged, at least 1
 */
public record FeedbackPolicy(double failureRate, int minimumUses) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** The default: more than half of at least 10 uses failed. */
    public static final FeedbackPolicy DEFAULT = new FeedbackPolicy(0.5, 10);

    /** @throws IllegalArgumentException outside the ranges above */
    public FeedbackPolicy {
        if (!(failureRate >= 0 && failureRate < 1)) {
            throw new IllegalArgumentException("failure rate " + failureRate + " is not in [0, 1)");
        }
        if (minimumUses < 1) {
            throw new IllegalArgumentException("minimum uses " + minimumUses + " is not at least 1");
        }
    }

    /** Whether {@code failures} of {@code uses} make a DSG doubtful. */
    public boolean doubtful(int uses, int failures) {
        return uses >= minimumUses && failures > failureRate * uses;
    }
}
