package macs.ofai.learning.esgm;

import java.rmi.RemoteException;
import java.util.Set;
import java.util.TreeMap;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.rmi.ApplicationSpaceStatus;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * A test-only ApplicationSpacesModule in memory, exported over real RMI by the tests, that can be
 * told to refuse calls (to show that the bridge retries and loses nothing acknowledged).
 */
final class InProcessApplicationSpacesModule implements ApplicationSpacesModuleInterface {

    private final TreeMap<String, ApplicationSpace> spaces = new TreeMap<>();
    volatile boolean refuse;
    volatile int calls;

    @Override
    public String getID() {
        return "test";
    }

    @Override
    public synchronized void addTrajectorySet(String applicationSpaceID, TrajectorySet set) throws RemoteException {
        calls++;
        if (refuse) {
            throw new RemoteException("refused by the test");
        }
        spaces.computeIfAbsent(applicationSpaceID, ApplicationSpace::new).addTrajectorySet(set);
    }

    @Override
    public synchronized Set<String> getApplicationSpaceIDs() {
        return Set.copyOf(spaces.keySet());
    }

    @Override
    public synchronized ApplicationSpace getApplicationSpace(String id) {
        return spaces.get(id);
    }

    @Override
    public synchronized int getNumberOfTrajectorySets(String id) {
        ApplicationSpace s = spaces.get(id);
        return s == null ? 0 : s.size();
    }

    @Override
    public synchronized Set<String> getTrajectorySetIDs(String id) {
        ApplicationSpace s = spaces.get(id);
        return s == null ? Set.of() : Set.copyOf(s.getTrajectorySetIDs());
    }

    @Override
    public synchronized TrajectorySet getTrajectorySet(String id, String setID) {
        ApplicationSpace s = spaces.get(id);
        return s == null ? null : s.getTrajectorySet(setID);
    }

    @Override
    public void addPartitioner(String id, String name, Partitioner partitioner) {
        throw new UnsupportedOperationException();
    }

    @Override
    public void addChannelExtractor(String id, String name, ChannelExtractor extractor) {
        throw new UnsupportedOperationException();
    }

    @Override
    public void addEventCharacteriser(String id, String name, EventCharacteriser characteriser) {
        throw new UnsupportedOperationException();
    }

    @Override
    public Partitioner getPartitioner(String id, String name) {
        return null;
    }

    @Override
    public ChannelExtractor getChannelExtractor(String id, String name) {
        return null;
    }

    @Override
    public EventCharacteriser getEventCharacteriser(String id, String name) {
        return null;
    }

    @Override
    public ApplicationSpaceStatus getStatus(String id) {
        return null;
    }

    @Override
    public void save() {
        throw new IllegalStateException("not saved");
    }
}
