package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.Objects;

/**
 * What a planner or executor reports after it used an affordance (spec 5.1.5, "there must be a
 * feedback, when the deliberation-part uses the information"): it applied {@code behaviour} where
 * the cue {@code cueEventID} was seen, expecting {@code predictedOutcomeEventID}, and observed
 * {@code observedOutcomeEventID}.
 *
 * @param behaviour               the behaviour applied
 * @param cueEventID              the cue event that was seen, or null for an affordance without a cue
 * @param predictedOutcomeEventID the outcome event the affordance predicted
 * @param observedOutcomeEventID  the outcome event observed, or null where the outcome matched no known event
 * @param reporter                who reports (a planner's name), for the record
 * @param usedAtMillis            when the affordance was used (epoch milliseconds)
 */
public record UsageReport(String behaviour, String cueEventID, String predictedOutcomeEventID,
        String observedOutcomeEventID, String reporter, long usedAtMillis) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** @throws NullPointerException where behaviour, predicted outcome or reporter is missing */
    public UsageReport {
        Objects.requireNonNull(behaviour, "behaviour");
        Objects.requireNonNull(predictedOutcomeEventID, "predictedOutcomeEventID");
        Objects.requireNonNull(reporter, "reporter");
    }

    /** Whether the observed outcome is the predicted one. */
    public boolean outcomeAsPredicted() {
        return predictedOutcomeEventID.equals(observedOutcomeEventID);
    }
}
