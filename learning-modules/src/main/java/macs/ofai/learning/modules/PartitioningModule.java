package macs.ofai.learning.modules;

import java.rmi.RemoteException;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.io.OutOfMemoryReport;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.PartitioningModuleInterface;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.tools.AdmittedClasses;
import macs.ofai.tools.ModuleParameter;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * The Partitioning Module (spec 3.3.2): learns a Partitioner of the configured class on an
 * ApplicationSpace it requests from an ApplicationSpacesModule, and stores it back there under
 * this module's ID.
 *
 * <p>Parameters: {@code Part} (PRE, POST, DURING or COMPLETE) and {@code Partitioner} (the class,
 * e.g. {@code macs.ofai.learning.partitioning.GraphPartitioner}; it is created through its
 * {@code (Part)} constructor, or its no-argument one whose {@code getPart()} must then agree).
 * The GraphPartitioner also takes the options of {@link GraphAlgorithmOptions}: MinimumSupport,
 * ActionRelatedChannels, ComparatorPackages and {@code Threshold:<comparator>[:<channel>]}.
 *
 * <p>{@link #main} is the spec 5.4 command {@code java macs.ofai.learning.modules.PartitioningModule
 * <ApplicationSpacesModule location> <ApplicationSpace ID>}; it runs
 * {@code macs.ofai.learning.partitioning.PartitioningJob}.
 */
public class PartitioningModule implements PartitioningModuleInterface {

    /** {@code Part}: the phase of the trajectories the Partitioner uses. */
    public static final Parameter<Part> PART = Parameter.choice("Part", Part.class).required()
            .description("the phase of the trajectories the Partitioner uses");
    /** {@code Partitioner}: the Partitioner class. */
    public static final Parameter<Class<? extends Partitioner>> PARTITIONER = ModuleParameter
            .className("Partitioner", Partitioner.class).required().description("the Partitioner class");

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = ParameterSchema.of("PartitioningModule", PART, PARTITIONER)
            .with(GraphAlgorithmOptions.PARTITIONER);

    private final String id;
    /** The copies of the spaces learned on, brought up to date each round (DESIGN 9). */
    private final ModuleSupport.Replicas replicas = new ModuleSupport.Replicas();
    private final Part part;
    private final Class<? extends Partitioner> partitionerClass;
    private final ParameterProvider parameters;
    private final GraphAlgorithmOptions options;

    /** @throws macs.ofai.tools.ParameterException naming the parameter at fault */
    public PartitioningModule(ParameterProvider p) {
        PARAMETERS.check(p);
        this.parameters = p;
        this.id = ModuleSupport.moduleID(p, "PartitioningModule");
        this.part = PART.get(p);
        this.partitionerClass = PARTITIONER.get(p);
        if (partitionerClass == GraphPartitioner.class) {
            options = GraphAlgorithmOptions.read(p);
        } else if (GraphAlgorithmOptions.PARTITIONER.firstGiven(p).isPresent()) {
            throw p.error(GraphAlgorithmOptions.PARTITIONER.firstGiven(p).get(),
                    "only the GraphPartitioner takes this option, not " + partitionerClass.getName());
        } else {
            options = null;
        }
        Partitioner probe = newPartitioner(); // fails now, not at the first partitioning
        if (probe.getPart() != part) {
            throw p.error(PARTITIONER.name(), partitionerClass.getName() + " works on part " + probe.getPart()
                    + " and has no (Part) constructor to make it work on " + part);
        }
    }

    private Partitioner newPartitioner() {
        if (options != null) {
            return new GraphPartitioner(part, options.thresholds(), options.actionRelatedChannels(),
                    options.minimumSupport(), options.comparatorPackages()).threads(options.threads());
        }
        return AdmittedClasses.instantiate(partitionerClass, Part.class, part, parameters, PARTITIONER.name());
    }

    @Override
    public String getID() {
        return id;
    }

    @Override
    public Part getPart() {
        return part;
    }

    /** The Partitioner class this module makes. */
    public Class<? extends Partitioner> getPartitionerClass() {
        return partitionerClass;
    }

    @Override
    public Partitioner partition(ApplicationSpacesModuleInterface appModule, String applicationSpaceID)
            throws RemoteException {
        Partitioner p;
        try {
            ApplicationSpace space = replicas.space(appModule, applicationSpaceID, false); // the sets suffice
            p = newPartitioner();
            p.partition(space);
        } catch (OutOfMemoryError e) {
            throw new RemoteException("PartitioningModule " + id + ": "
                    + OutOfMemoryReport.message("partitioning ApplicationSpace '" + applicationSpaceID + "'"));
        }
        appModule.addPartitioner(applicationSpaceID, id, p);
        return p;
    }

    /**
     * The spec 5.4 command: partitions ApplicationSpace {@code args[1]} of the ApplicationSpacesModule
     * stored at {@code args[0]}, writing the result files into the working directory and the module
     * with the new Partitioner to {@code <location>_new}.
     */
    public static void main(String[] args) {
        macs.ofai.tools.SerialFilter.install();
        macs.ofai.learning.partitioning.PartitioningJob.main(args);
    }
}
