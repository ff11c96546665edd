package macs.ofai.learning.modules.evaluation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.TreeSet;

import macs.ofai.learning.modules.repository.LearnedPartition;
import org.junit.jupiter.api.Test;

/** The evaluation's scores on constructed cases whose answers are known by hand. */
class EvaluationScoresTest {

    @Test
    void aClassNeverPredictedHasRecallZeroAndCountsInTheMacroF1() {
        // 8 FREE, 2 PUSHED; PUSHED is never predicted
        List<String> truth = List.of("FREE", "FREE", "FREE", "FREE", "FREE", "FREE", "FREE", "FREE", "PUSHED", "PUSHED");
        List<String> predicted = List.of("FREE", "FREE", "FREE", "FREE", "FREE", "FREE", "FREE", "FREE", "FREE", "FREE");
        ClassScores s = ClassScores.of(truth, predicted);
        assertEquals(0.0, s.perClass().get("PUSHED").recall());
        assertEquals(0.0, s.perClass().get("PUSHED").f1());
        assertTrue(Double.isNaN(s.perClass().get("PUSHED").precision()), "never predicted: no precision");
        assertEquals(1.0, s.perClass().get("FREE").recall());
        assertEquals(0.8, s.perClass().get("FREE").precision(), 1e-12);
        // FREE F1 = 2·8/(8+10) = 0.888…; macro = (0.888… + 0) / 2
        assertEquals(8.0 / 9.0 / 2, s.macroF1(), 1e-12);
        assertEquals(0.8, s.accuracy(), 1e-12);
    }

    @Test
    void unknownIsWrongForEveryClassAndAColumnOfItsOwn() {
        List<String> truth = List.of("BLOCKED", "BLOCKED", "FREE", "FREE");
        List<String> predicted = java.util.Arrays.asList("BLOCKED", null, "FREE", "BLOCKED"); // null: no answer
        ClassScores s = ClassScores.of(truth, predicted);
        assertEquals(List.of(ClassScores.UNKNOWN), s.predicted());
        assertEquals(1, s.count("BLOCKED", ClassScores.UNKNOWN));
        assertEquals(0.5, s.perClass().get("BLOCKED").recall());
        assertEquals(0.5, s.perClass().get("BLOCKED").precision());
        assertEquals(0.5, s.accuracy());
        // BLOCKED F1 = 2·1/(2+2) = 0.5, FREE F1 = 2·1/(2+1) = 0.666…
        assertEquals((0.5 + 2.0 / 3) / 2, s.macroF1(), 1e-12);
    }

    static LearnedPartition dsg(int n, String... members) {
        return new LearnedPartition(n, new TreeSet<>(List.of(members)), List.of());
    }

    @Test
    void aSingletonDsgDoesNotCountAsLearningAClass() {
        List<String> sets = List.of("a", "b", "c", "d", "e", "f");
        List<String> truth = List.of("FREE", "FREE", "FREE", "PUSHED", "PUSHED", "BLOCKED");
        // each PUSHED set alone in a DSG, BLOCKED alone too; FREE exactly; a DSG of FREE and PUSHED
        List<LearnedPartition> dsgs = List.of(dsg(0, "a", "b", "c"), dsg(1, "d"), dsg(2, "e"), dsg(3, "f"),
                dsg(4, "a", "b", "c", "d", "e"));
        List<AffordanceEvaluation.PartitionQuality> q = AffordanceEvaluation.partitionQuality(dsgs, sets, truth);
        var byClass = new java.util.TreeMap<String, AffordanceEvaluation.PartitionQuality>();
        q.forEach(x -> byClass.put(x.truthClass(), x));
        assertEquals(1.0, byClass.get("FREE").jaccard());
        assertEquals(0, byClass.get("FREE").dsg());
        // the singletons do not count; the best DSG holding PUSHED sets is DSG 4: 2 of 5
        assertEquals(0.4, byClass.get("PUSHED").jaccard(), 1e-12);
        assertEquals(4, byClass.get("PUSHED").dsg());
        assertEquals(0.0, byClass.get("BLOCKED").jaccard(), "a class only a singleton DSG holds is not learned");
        assertEquals(-1, byClass.get("BLOCKED").dsg());
        // TRAVERSABLE = everything but BLOCKED = a … e: DSG 4 exactly
        assertEquals(1.0, byClass.get("TRAVERSABLE").jaccard());
        assertEquals(4, byClass.get("TRAVERSABLE").dsg());
    }

    @Test
    void theMajorityIsTheMostFrequentClass() {
        assertEquals("FREE", AffordanceEvaluation.majority(List.of("PUSHED", "FREE", "FREE", "BLOCKED")));
    }
}
