package macs.ofai.learning.modules.rmi;

import java.rmi.Remote;
import java.rmi.RemoteException;
import java.util.List;
import java.util.Set;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.repository.Affordance;
import macs.ofai.learning.modules.repository.AffordanceEvent;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.CuePrediction;
import macs.ofai.learning.modules.repository.DoubtfulDsg;
import macs.ofai.learning.modules.repository.LearningRun;
import macs.ofai.learning.modules.repository.OutcomePrediction;
import macs.ofai.learning.modules.repository.RepositoryStatus;
import macs.ofai.learning.modules.repository.TrackRecord;
import macs.ofai.learning.modules.repository.UsageReport;

/**
 * The Affordance Representation Repository (spec 4.2, which leaves it unspecified; our
 * specification): n:m:l relations between cue events, behaviours and outcome events, each event
 * described by its channels, partition and characterisers. Written by DataSupplyControl, read by
 * the deliberative and executive parts of the control architecture, which report back how the
 * affordances they used turned out (spec 5.1.5); the PartitioningControlModule asks for the DSGs
 * that proved doubtful and re-partitions their spaces.
 */
public interface AffordanceRepresentationRepositoryInterface extends Remote {

    /** The repository's ID. */
    String getID() throws RemoteException;

    /**
     * Replaces everything stored for {@code affordances.behaviour()}; durable when it returns.
     *
     * @throws RemoteException if it could not be persisted (then nothing changed)
     */
    void putBehaviourAffordances(BehaviourAffordances affordances) throws RemoteException;

    /** Ends a behaviour's current learning (it stays in the history); committed when it returns. @return whether there was one */
    boolean removeBehaviour(String behaviour) throws RemoteException;

    /** The behaviours with affordances, in order. */
    Set<String> getBehaviours() throws RemoteException;

    /** Everything stored for {@code behaviour}, or null. */
    BehaviourAffordances getBehaviourAffordances(String behaviour) throws RemoteException;

    /** The affordances of {@code behaviour} (its relations with their events), by falling support. */
    List<Affordance> getAffordances(String behaviour) throws RemoteException;

    /** The event of that ID, or null. */
    AffordanceEvent getEvent(String eventID) throws RemoteException;

    /**
     * The outcomes the cue events {@code cueEventIDs} predict, over every behaviour (or only
     * {@code behaviour} where it is not null), by falling number of matched cues, then support.
     */
    List<OutcomePrediction> predictOutcomes(String behaviour, Set<String> cueEventIDs) throws RemoteException;

    /**
     * What {@code behaviour} will do where its pre-application view is {@code cues} (a
     * TrajectorySet whose cue channels hold samples before its begin of application): the outcome
     * events with their probabilities, the cue event, its support, the confidence, and whether the
     * situation is unknown ({@link CuePrediction}).
     *
     * @throws IllegalArgumentException if there is no such behaviour, the set lacks a cue channel,
     *                                  or the behaviour has nothing to foresee with (the message says which)
     */
    CuePrediction predict(String behaviour, TrajectorySet cues) throws RemoteException;

    /** The named EventCharacteriser of {@code behaviour}'s entry, or null. */
    EventCharacteriser getEventCharacteriser(String behaviour, String name) throws RemoteException;

    /** Grows with every change of the affordances (push, removal, import, a DSG marked doubtful). */
    long getRevision() throws RemoteException;

    /**
     * Stores what a planner observed after using an affordance of the behaviour's current
     * learning; committed when it returns. Where the reports of the affordance's DSG now fail
     * beyond the configured rate over at least the configured number of uses, the DSG is marked
     * doubtful.
     *
     * @return the affordance's track record after this report
     * @throws IllegalArgumentException if the current learning has no such affordance, or the
     *                                  observed outcome is none of its outcome events
     * @throws RemoteException          if it could not be stored
     */
    TrackRecord reportUsage(UsageReport report) throws RemoteException;

    /** The track records of {@code behaviour}'s current affordances, by DSG; empty where it has none. */
    List<TrackRecord> getTrackRecords(String behaviour) throws RemoteException;

    /** The DSGs of current learnings marked doubtful, by behaviour and DSG. */
    List<DoubtfulDsg> getDoubtfulDsgs() throws RemoteException;

    /** Every learning run of {@code behaviour}, oldest first; empty where it has none. */
    List<LearningRun> getHistory(String behaviour) throws RemoteException;

    /** Database, schema version, counts, the feedback policy and the doubtful DSGs, for {@code status}. */
    RepositoryStatus getRepositoryStatus() throws RemoteException;
}
