package macs.ofai.learning.modules.rmi;

import java.rmi.Remote;
import java.rmi.RemoteException;
import java.util.List;
import java.util.Set;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.modules.repository.Affordance;
import macs.ofai.learning.modules.repository.AffordanceEvent;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.OutcomePrediction;

/**
 * The Affordance Representation Repository (spec 4.2, which leaves it unspecified; our
 * specification): n:m:l relations between cue events, behaviours and outcome events, each event
 * described by its channels, partition and characterisers. Written by DataSupplyControl, read by
 * the deliberative and executive parts of the control architecture.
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

    /** Removes a behaviour's entry; durable when it returns. @return whether there was one */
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

    /** The named EventCharacteriser of {@code behaviour}'s entry, or null. */
    EventCharacteriser getEventCharacteriser(String behaviour, String name) throws RemoteException;

    /** Grows with every change stored. */
    long getRevision() throws RemoteException;
}
