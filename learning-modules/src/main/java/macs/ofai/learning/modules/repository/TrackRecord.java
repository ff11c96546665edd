package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;

/**
 * The track record of one affordance of the current learning of a behaviour: how often planners
 * reported using it and how often its predicted outcome did not follow.
 *
 * @param behaviour     the behaviour
 * @param runID         the learning run the affordance belongs to
 * @param dsg           the partition (DSG) of the outcome event
 * @param cueEventID    the cue event, or null
 * @param outcomeEventID the predicted outcome event
 * @param uses          usage reports received
 * @param failures      reports whose observed outcome was not the predicted one
 * @param doubtful      whether the DSG is marked doubtful
 */
public record TrackRecord(String behaviour, long runID, int dsg, String cueEventID, String outcomeEventID, int uses,
        int failures, boolean doubtful) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** The failed fraction of the uses; 0 where there was none. */
    public double failureRate() {
        return uses == 0 ? 0 : (double) failures / uses;
    }
}
