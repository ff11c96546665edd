package macs.ofai.learning.modules.learningcontrol;

import java.rmi.NotBoundException;
import java.rmi.RemoteException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpaceStatus;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.RelevantSensorChannelExtractionControlModule;
import macs.ofai.learning.modules.rmi.RelevantSensorChannelExtractionModuleInterface;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * Extracts the relevant channels of a space whenever its Partitioner changed (spec 3.1): every
 * {@code UpdateInterval} seconds it compares the revision of each space's Partitioner with the
 * one last extracted for, and where it grew invokes every module listed in
 * {@code RelevantSensorChannelExtractionModuleInterface} (one or more URLs, e.g. an OUTCOME and a
 * CUE extractor). {@code Partitioner} optionally names the Partitioner to follow (default: the
 * space's only one).
 */
public final class RelevantSensorChannelExtractionControlModuleBasic extends PollingControlModule
        implements RelevantSensorChannelExtractionControlModule {

    /** The accepted parameters. */
    /** {@code RelevantSensorChannelExtractionModuleInterface}: the extraction modules to invoke. */
    public static final Parameter<List<RmiEndpoints.ModuleURL>> EXTRACTION_MODULES = RmiEndpoints.ModuleURL
            .listParameter("RelevantSensorChannelExtractionModuleInterface").required()
            .description("the RelevantSensorChannelExtractionModules to invoke (e.g. an OUTCOME and a CUE one)");

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = followingSchema("RelevantSensorChannelExtractionControlModuleBasic")
            .and(EXTRACTION_MODULES);

    private final List<RmiEndpoints.ModuleURL> extractors;
    /** (space, extractor URL) to the Partitioner revision extracted for. */
    private final Map<String, Long> done = new ConcurrentHashMap<>();

    public RelevantSensorChannelExtractionControlModuleBasic(ParameterProvider p) {
        super(p, PARAMETERS, "RelevantSensorExtractionControlModule");
        this.extractors = EXTRACTION_MODULES.get(p);
        startChecking();
    }

    @Override
    protected Set<String> check() throws RemoteException, NotBoundException {
        ApplicationSpacesModuleInterface asm = appModule();
        Set<String> acted = new TreeSet<>();
        for (Followed f : followedSpaces(asm)) {
            String spaceID = f.spaceID();
            ApplicationSpaceStatus status = f.status();
            String name = f.partitioner();
            long revision = status.partitioners().get(name);
            List<RmiEndpoints.ModuleURL> due = new ArrayList<>();
            for (RmiEndpoints.ModuleURL url : extractors) {
                if (done.getOrDefault(spaceID + "\u0000" + url, 0L) != revision) {
                    due.add(url);
                }
            }
            if (due.isEmpty()) {
                continue;
            }
            if (runFor(spaceID, "extracting channels of '" + spaceID + "'", () -> {
                boolean any = false;
                for (RmiEndpoints.ModuleURL url : due) {
                    String task = "extracting channels of '" + spaceID + "' with " + url;
                    try {
                        long t0 = System.nanoTime();
                        ChannelExtractor e = lookup(url, RelevantSensorChannelExtractionModuleInterface.class)
                                .extractRelevantSensorChannels(asm, spaceID, name);
                        long ms = (System.nanoTime() - t0) / 1_000_000;
                        done.put(spaceID + "\u0000" + url, revision);
                        invoked();
                        any = true;
                        succeeded(task);
                        List<String> per = new ArrayList<>();
                        for (int k = 0; k < e.getNumberOfPartitions(); k++) {
                            per.add(k + ": " + e.getRelevantChannels(k));
                        }
                        log.info("{}: extracted the {} channels of '{}' (Partitioner {}, revision {}) with {} in {} ms: {}",
                                getID(), e.getType(), spaceID, name, revision, url, ms, per.isEmpty() ? "no partition" : per);
                    } catch (RemoteException | NotBoundException | RuntimeException e) {
                        failed(task, e);
                    }
                }
                return any;
            })) {
                acted.add(spaceID);
            }
        }
        return acted;
    }

    @Override
    public Set<String> checkNow() {
        return checkNowInternal();
    }
}
