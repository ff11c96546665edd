package macs.ofai.learning.modules;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.ObjectOutputStream;
import java.rmi.Remote;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.Map;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.modules.it.ModuleProcesses;
import macs.ofai.learning.modules.learningcontrol.DataSupplyControl;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.DerivedObjects;
import macs.ofai.learning.modules.rmi.SetsSince;
import macs.ofai.tools.ParameterProvider;

/**
 * The narrow calls (issue 26 item 2, DESIGN 9), over real RMI in one JVM: a learning round —
 * partitioning, channel extraction, characterisation, the affordances for the repository — asks
 * for no whole copy of the space; the second round fetches only the sets added since the first;
 * the affordances from the derived objects equal those from the whole space.
 */
class NarrowCallsTest {
    private Registry registry;
    private ApplicationSpacesModule asm;
    private PartitioningModule pm;
    private RelevantSensorChannelExtractionModule rsce;
    private EventCharacterisationModule ec;
    private ApplicationSpacesModuleInterface stub;

    @BeforeEach
    void start() throws Exception {
        int port = ModuleProcesses.freePort();
        registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "narrow"), "ApplicationSpacesModule"));
        registry.rebind("ApplicationSpacesModule", RmiEndpoints.export(asm, "127.0.0.1"));
        stub = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
        pm = new PartitioningModule(ParameterProvider.of(Map.of("Part", "POST",
                "Partitioner", "macs.ofai.learning.partitioning.GraphPartitioner"), "GraphPartitioner"));
        rsce = new RelevantSensorChannelExtractionModule(ParameterProvider.of(Map.of("Type", "OUTCOME", "ChannelExtractor",
                "macs.ofai.learning.channelExtraction.GraphChannelExtractor"), "RelevantSensorChannelExtractionModule"));
        ec = new EventCharacterisationModule(ParameterProvider.of(Map.of(), "EventCharacteriserModule"));
        for (TrajectorySet s : DemoData.actionA().getTrajectorySets()) {
            stub.addTrajectorySet(DemoData.SPACE, s);
        }
    }

    @AfterEach
    void stop() throws Exception {
        for (Remote r : new Remote[] {asm, registry}) {
            UnicastRemoteObject.unexportObject(r, true);
        }
    }

    private void round() throws Exception {
        pm.partition(stub, DemoData.SPACE);
        rsce.extractRelevantSensorChannels(stub, DemoData.SPACE, null);
        ec.characteriseEvents(stub, DemoData.SPACE, null, "RelevantSensorChannelExtractionModule");
        DerivedObjects d = stub.getDerivedObjects(DemoData.SPACE);
        assertNotNull(DataSupplyControl.affordancesOf(d, "GraphPartitioner", stub.getID()));
    }

    @Test
    void aLearningRoundAsksForNoWholeSpace() throws Exception {
        round();
        assertEquals(0, asm.wholeCopies(), "a learning module asked for the whole space");
        long before = stub.getRevision(DemoData.SPACE);
        TrajectorySet extra = renamed("ts00", "ts04");
        stub.addTrajectorySet(DemoData.SPACE, extra);
        assertTrue(stub.getRevision(DemoData.SPACE) > before);
        SetsSince since = stub.getTrajectorySetsSince(DemoData.SPACE, before);
        assertEquals(java.util.Set.of("ts04"), since.setIDs(), "only the set added since");
        assertEquals(5, since.trajectorySetIDs().size());
        round();
        assertEquals(0, asm.wholeCopies());
        assertEquals(5, stub.getPartitioner(DemoData.SPACE, "GraphPartitioner").getMembers(0).size()
                + stub.getPartitioner(DemoData.SPACE, "GraphPartitioner").getMembers(1).size(),
                "the second round partitioned the new set too");
    }

    @Test
    void aCopyCatchesUpWithWhatChangedAndIsMadeAgainAfterARestart() throws Exception {
        SpaceReplica r = new SpaceReplica(DemoData.SPACE);
        ApplicationSpace first = r.refresh(stub);
        assertEquals(4, first.size());
        assertEquals(4, r.setsFetched());
        stub.addTrajectorySet(DemoData.SPACE, renamed("ts01", "ts05"));
        ApplicationSpace second = r.refresh(stub);
        assertEquals(5, second.size());
        assertEquals(5, r.setsFetched(), "only the new set was fetched");
        // another module (a restart): another epoch, so the copy is made again from every set
        ApplicationSpacesModule other = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "narrow"),
                "ApplicationSpacesModule"));
        other.addTrajectorySet(DemoData.SPACE, DemoData.actionA().getTrajectorySet("ts02"));
        ApplicationSpace third = r.refresh(other);
        assertEquals(java.util.Set.of("ts02"), third.getTrajectorySetIDs());
        other.close();
    }

    @Test
    void theAffordancesFromTheDerivedObjectsAreTheSpaces() throws Exception {
        round();
        ApplicationSpace whole = asm.getApplicationSpace(DemoData.SPACE);
        BehaviourAffordances a = DataSupplyControl.affordancesOf(whole, "GraphPartitioner", "narrow");
        BehaviourAffordances b = DataSupplyControl.affordancesOf(stub.getDerivedObjects(DemoData.SPACE), "GraphPartitioner",
                "narrow");
        assertEquals(a.events(), b.events());
        assertEquals(a.relations(), b.relations());
        assertEquals(a.partitions(), b.partitions());
        assertEquals(a.trajectorySetIDs(), b.trajectorySetIDs());
        // what a round ships: the derived objects are a small part of the whole space
        long wholeBytes = bytes(whole);
        long derivedBytes = bytes(stub.getDerivedObjects(DemoData.SPACE));
        System.out.println("NarrowCallsTest: the demo space " + wholeBytes + " bytes, its derived objects " + derivedBytes);
    }

    /** The demo's set {@code from} under the ID {@code to}. */
    private static TrajectorySet renamed(String from, String to) {
        TrajectorySet s = DemoData.actionA().getTrajectorySet(from);
        TrajectorySet t = new TrajectorySet(to);
        s.getTrajectories().forEach(t::add);
        if (s.hasApplicationMarkers()) {
            t.setBeginOfApplication(s.getBeginOfApplication());
            t.setEndOfApplication(s.getEndOfApplication());
        }
        return t;
    }

    static long bytes(Object o) throws IOException {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(b)) {
            out.writeObject(o);
        }
        return b.size();
    }
}
