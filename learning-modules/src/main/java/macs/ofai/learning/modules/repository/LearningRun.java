package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.List;

/**
 * One push of a behaviour's affordances as the repository's history keeps it.
 *
 * @param runID           the run's number (grows with every push)
 * @param behaviour       the behaviour
 * @param partitioner     the Partitioner's name in the space
 * @param learnedAtMillis when DataSupplyControl derived it
 * @param storedAtMillis  when the repository committed it
 * @param trajectorySets  the number of TrajectorySets it was learned from
 * @param affordances     its relations
 * @param source          "push", or "import &lt;folder&gt;" for a run imported from the pre-database store
 * @param current         whether it is the behaviour's current run
 * @param replacedBy      the run that replaced it, or 0
 * @param doubtfulDsgs    its DSGs marked doubtful
 */
public record LearningRun(long runID, String behaviour, String partitioner, long learnedAtMillis, long storedAtMillis,
        int trajectorySets, int affordances, String source, boolean current, long replacedBy, List<Integer> doubtfulDsgs)
        implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public LearningRun {
        doubtfulDsgs = List.copyOf(doubtfulDsgs);
    }
}
