package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.List;

/**
 * What the repository holds and how it judges feedback, for {@code bin/architecture status}.
 *
 * @param id              the module ID
 * @param database        the database: kind and location, never a credential
 * @param schemaVersion   the schema version the database is at
 * @param revision        grows with every change of the affordances
 * @param behaviours      behaviours with a current learning
 * @param affordances     relations of the current learnings
 * @param runs            learning runs kept (current and replaced)
 * @param usageReports    usage reports received
 * @param policy          when a DSG is doubtful
 * @param doubtful        the doubtful DSGs of current learnings
 */
public record RepositoryStatus(String id, String database, int schemaVersion, long revision, int behaviours,
        int affordances, int runs, long usageReports, FeedbackPolicy policy, List<DoubtfulDsg> doubtful)
        implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public RepositoryStatus {
        doubtful = List.copyOf(doubtful);
    }
}
